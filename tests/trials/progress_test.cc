// The progress line: the bar fills with the share done, the rate and the
// time left follow from the elapsed time.
#include "lynxstack/trials/progress.h"

#include <gtest/gtest.h>

namespace lynxstack::trials {
namespace {

TEST(Progress, LineShowsTheShareTheRateAndTheTimeLeft) {
  EXPECT_EQ(Progress::Line(5, 20, 10.0, 20),
            "[#####...............] 5/20  0.50 trials/s  0:30 left");
  EXPECT_EQ(Progress::Line(20, 20, 125.0, 10), "[##########] 20/20  0.16 trials/s  2:05 elapsed");
  EXPECT_EQ(Progress::Line(0, 7, 0.0, 7), "[.......] 0/7  0.00 trials/s  0:00 elapsed");
}

}  // namespace
}  // namespace lynxstack::trials
