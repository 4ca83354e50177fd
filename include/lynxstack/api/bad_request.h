#pragma once

// Bad input at the library's edge (a name, a value, a file's content): the
// one-line message says what is wrong and where. The command exits 2 on
// it, the Python package raises ValueError.

#include <stdexcept>

namespace lynxstack::api {

class BadRequest : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

}  // namespace lynxstack::api
