#include "lynxstack/core/demand.h"

#include <gtest/gtest.h>

namespace lynxstack {
namespace {

// A broken invariant stops the program, naming the file, line and condition;
// one that holds does nothing.
TEST(DemandDeathTest, ABrokenInvariantAbortsWithWhereAndWhat) {
  LYNX_DEMAND(1 + 1 == 2);
  EXPECT_DEATH(
      LYNX_DEMAND(1 + 1 == 3),
      "lynxstack: internal error: .*demand_test.cc:[0-9]+: failed LYNX_DEMAND\\(1 \\+ 1 == 3\\)");
}

}  // namespace
}  // namespace lynxstack
