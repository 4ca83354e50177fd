#pragma once

// LYNX_DEMAND(condition): an invariant of lynxstack's own code (not a check
// of a caller's input: those throw or return a status). If it is broken the
// program stops with the file, line and condition on stderr, in every build
// type, as Drake's DRAKE_DEMAND does: a broken invariant is a bug, and going
// on would give a silently wrong number.

namespace lynxstack::internal {

[[noreturn]] void Abort(const char* condition, const char* file, int line);

}  // namespace lynxstack::internal

#define LYNX_DEMAND(condition)                                                      \
  do {                                                                              \
    if (!(condition)) ::lynxstack::internal::Abort(#condition, __FILE__, __LINE__); \
  } while (false)
