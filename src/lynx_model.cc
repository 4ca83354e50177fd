#include "lynxstack/core/lynx_model.h"

#include <cmath>
#include <string>

#include "lynxstack/core/field_check.h"

namespace lynxstack {

double GripperModel::FingerTravelM(double command_mm) const {
  return (30.0 - command_mm) / 45.0 * 30.0 * 1e-3;
}

double GripperModel::HalfOpeningM(double command_mm) const {
  return open_half_width_m - FingerTravelM(command_mm);
}

LynxModel LynxModel::Al5d() {
  LynxModel m;
  // docs/COURSE.md DH table, converted from mm.
  m.dh = {{{0.0, -M_PI / 2, 0.0762, 0.0},
           {0.14605, 0.0, 0.0, -M_PI / 2},
           {0.187325, 0.0, 0.0, M_PI / 2},
           {0.0, -M_PI / 2, 0.0, -M_PI / 2},
           {0.0, 0.0, 0.068, 0.0}}};
  m.limits = {{{-1.4, 1.4, 3.67, 10.0},
               {-1.2, 1.4, 3.32, 10.0},
               {-1.8, 1.7, 3.67, 10.0},
               {-1.9, 1.7, 6.98, 10.0},
               {-2.0, 1.5, 6.98, 10.0}}};
  m.gains = {{{50.0, 0.0, 4.0, 1.0},
              {50.0, 100.0, 3.0, 1.0},
              {50.0, 100.0, 3.0, 1.0},
              {50.0, 0.01, 2.0, 1.0},
              {50.0, 0.005, 1.0, 1.0}}};
  const double a2 = m.dh[1].a_m, a3 = m.dh[2].a_m;
  m.link_com_m = {Eigen::Vector3d(0.0, 0.015, 0.0), Eigen::Vector3d(-a2 / 2, 0.0, 0.0),
                  Eigen::Vector3d(-a3 / 2, 0.0, 0.0), Eigen::Vector3d(0.0, 0.0, 0.017),
                  Eigen::Vector3d(0.0, 0.0, -0.037)};
  return m;
}

JointVector LynxModel::lower_limits() const {
  JointVector v;
  for (int i = 0; i < kNumArmJoints; ++i) v[i] = limits[i].lower_rad;
  return v;
}

JointVector LynxModel::upper_limits() const {
  JointVector v;
  for (int i = 0; i < kNumArmJoints; ++i) v[i] = limits[i].upper_rad;
  return v;
}

JointVector LynxModel::velocity_limits() const {
  JointVector v;
  for (int i = 0; i < kNumArmJoints; ++i) v[i] = limits[i].velocity_rad_per_s;
  return v;
}

bool LynxModel::WithinLimits(const JointVector& q, double tolerance_rad) const {
  for (int i = 0; i < kNumArmJoints; ++i) {
    if (!(q[i] >= limits[i].lower_rad - tolerance_rad &&
          q[i] <= limits[i].upper_rad + tolerance_rad)) {
      return false;
    }
  }
  return true;
}

bool LynxModel::IsValid(std::string* why) const {
  auto fail = [why](const char* message) {
    if (why != nullptr) *why = message;
    return false;
  };
  // The analytic IK assumes: joint 1 a vertical yaw joint at height d1; joints
  // 2 and 3 parallel pitch joints with lengths a2, a3 and no offsets; joint 4
  // a pitch joint intersecting them at the wrist centre; joint 5 along the
  // approach axis with the tool d5 beyond the wrist centre.
  const double kTol = 1e-12;
  if (std::abs(dh[0].a_m) > kTol || std::abs(dh[0].alpha_rad + M_PI / 2) > kTol ||
      std::abs(dh[1].alpha_rad) > kTol || std::abs(dh[1].d_m) > kTol ||
      std::abs(dh[2].alpha_rad) > kTol || std::abs(dh[2].d_m) > kTol ||
      std::abs(dh[3].a_m) > kTol || std::abs(dh[3].alpha_rad + M_PI / 2) > kTol ||
      std::abs(dh[3].d_m) > kTol || std::abs(dh[4].a_m) > kTol ||
      std::abs(dh[4].alpha_rad) > kTol) {
    return fail("DH table does not have the AL5D structure the analytic IK needs");
  }
  FieldCheck check(why);
  check.Greater("dh[0].d_m", dh[0].d_m, 0.0)
      .Greater("dh[1].a_m", dh[1].a_m, 0.0)
      .Greater("dh[2].a_m", dh[2].a_m, 0.0)
      .AtLeast("dh[4].d_m", dh[4].d_m, 0.0);
  for (std::size_t i = 0; i < limits.size(); ++i) {
    const JointLimit& l = limits[i];
    const std::string j = "limits[" + std::to_string(i) + "].";
    check.Greater((j + "lower_rad").c_str(), l.lower_rad, -M_PI)
        .AtMost((j + "upper_rad").c_str(), l.upper_rad, M_PI)
        .Greater((j + "upper_rad").c_str(), l.upper_rad, l.lower_rad)
        .Greater((j + "velocity_rad_per_s").c_str(), l.velocity_rad_per_s, 0.0)
        .Greater((j + "effort_N_m").c_str(), l.effort_N_m, 0.0);
  }
  return check.ok();
}

}  // namespace lynxstack
