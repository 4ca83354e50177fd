#include "lynxstack/core/demand.h"

#include <cstdio>
#include <cstdlib>

namespace lynxstack::internal {

void Abort(const char* condition, const char* file, int line) {
  std::fprintf(stderr, "lynxstack: internal error: %s:%d: failed LYNX_DEMAND(%s)\n", file, line,
               condition);
  std::abort();
}

}  // namespace lynxstack::internal
