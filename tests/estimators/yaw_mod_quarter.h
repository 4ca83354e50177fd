// A block's measured yaw as the camera reports it: only known modulo a
// quarter turn (a cube looks the same turned by pi/2), given in [0, pi/2).
#pragma once

#include <cmath>

#include "lynxstack/estimators/turntable_model.h"

namespace lynxstack::test {

inline double YawModQuarter(double yaw_rad) {
  const double y = estimators::WrapQuarterTurn(yaw_rad);
  return y < 0 ? y + M_PI / 2 : y;
}

}  // namespace lynxstack::test
