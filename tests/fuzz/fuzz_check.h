#pragma once

// What every fuzz target shares: the libFuzzer entry point, and the way a
// target reports a broken promise. A parser may reject its input only in the
// way its header documents (its error type, or false with a reason); any
// other exception escapes to libFuzzer, which reports it as a crash, and a
// result that breaks an invariant (a NaN passed on, a rotation that is not
// one) aborts here with what was wrong.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace lynxstack::fuzz {

[[noreturn]] inline void Broken(const std::string& what) {
  std::fprintf(stderr, "fuzz: broken invariant: %s\n", what.c_str());
  std::abort();
}

inline void Check(bool ok, const char* what) {
  if (!ok) Broken(what);
}

inline std::string Text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace lynxstack::fuzz
