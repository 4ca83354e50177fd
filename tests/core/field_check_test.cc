#include "lynxstack/core/field_check.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "lynxstack/core/lynx_model.h"

namespace lynxstack {
namespace {

TEST(FieldCheck, NamesTheFieldItsValueAndTheBound) {
  std::string why = "stale";
  EXPECT_TRUE(FieldCheck(&why).Greater("a", 1.0, 0.0).ok());
  EXPECT_EQ(why, "");
  EXPECT_FALSE(FieldCheck(&why).Greater("window_s", -1.0, 0.0).ok());
  EXPECT_EQ(why, "window_s = -1: must be > 0");
  EXPECT_FALSE(FieldCheck(&why).AtLeast("max_iterations", 0, 1).ok());
  EXPECT_EQ(why, "max_iterations = 0: must be >= 1");
  EXPECT_FALSE(FieldCheck(&why).Below("p", 1.0, 1.0).ok());
  EXPECT_EQ(why, "p = 1: must be < 1");
  EXPECT_FALSE(FieldCheck(&why).AtMost("rate_hz", 2000.0, 1000.0).ok());
  EXPECT_EQ(why, "rate_hz = 2000: must be <= 1000");
  EXPECT_FALSE(FieldCheck(&why).Finite("z", std::numeric_limits<double>::infinity()).ok());
  EXPECT_EQ(why, "z = inf: must be finite");
  EXPECT_FALSE(FieldCheck(&why).Nested("fit", false, "yaw_sigma_rad = 0: must be > 0").ok());
  EXPECT_EQ(why, "fit.yaw_sigma_rad = 0: must be > 0");
  // A null why is allowed.
  EXPECT_FALSE(FieldCheck(nullptr).Greater("a", 0.0, 0.0).ok());
}

TEST(FieldCheck, NanFailsEveryComparisonAndTheFirstFailureIsKept) {
  const double nan = std::nan("");
  std::string why;
  for (int k = 0; k < 4; ++k) {
    FieldCheck check(&why);
    if (k == 0) check.Greater("x", nan, 0.0);
    if (k == 1) check.AtLeast("x", nan, 0.0);
    if (k == 2) check.Below("x", nan, 0.0);
    if (k == 3) check.AtMost("x", nan, 0.0);
    EXPECT_FALSE(check.ok()) << k;
    EXPECT_EQ(why.rfind("x = nan", 0), 0u) << why;
  }
  FieldCheck check(&why);
  check.Greater("first", 0.0, 1.0).Greater("second", 0.0, 1.0).Greater("third", 2.0, 1.0);
  EXPECT_FALSE(check.ok());
  EXPECT_EQ(why, "first = 0: must be > 1");
}

TEST(LynxModel, DefaultsAreValidAndABadLimitIsNamed) {
  std::string why;
  EXPECT_TRUE(LynxModel::Al5d().IsValid(&why)) << why;
  LynxModel m = LynxModel::Al5d();
  m.limits[2].upper_rad = m.limits[2].lower_rad - 0.1;
  EXPECT_FALSE(m.IsValid(&why));
  EXPECT_EQ(why.rfind("limits[2].upper_rad = ", 0), 0u) << why;
  m = LynxModel::Al5d();
  m.limits[4].effort_N_m = 0.0;
  EXPECT_FALSE(m.IsValid(&why));
  EXPECT_EQ(why, "limits[4].effort_N_m = 0: must be > 0");
  m = LynxModel::Al5d();
  m.dh[1].a_m = -0.1;
  EXPECT_FALSE(m.IsValid(&why));
  EXPECT_EQ(why, "dh[1].a_m = -0.1: must be > 0");
}

}  // namespace
}  // namespace lynxstack
