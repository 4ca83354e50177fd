#pragma once

// The Lynx AL5D as the course modelled it (docs/COURSE.md, "The robot"), in SI units.
// An immutable description: algorithms take it by const reference.

#include <Eigen/Core>
#include <array>
#include <string>

namespace lynxstack {

inline constexpr int kNumArmJoints = 5;

// Joint positions q1..q5 (rad): base yaw, shoulder, elbow, wrist tilt, wrist
// rotate. The gripper is separate (GripperModel).
using JointVector = Eigen::Matrix<double, kNumArmJoints, 1>;

// One row of a standard Denavit-Hartenberg table:
//   X_{i-1,i} = Rz(theta_offset + q_i) * Tz(d) * Tx(a) * Rx(alpha).
struct DhRow {
  double a_m = 0.0;
  double alpha_rad = 0.0;
  double d_m = 0.0;
  double theta_offset_rad = 0.0;
};

struct JointLimit {
  double lower_rad = 0.0;
  double upper_rad = 0.0;
  double velocity_rad_per_s = 0.0;
  double effort_N_m = 0.0;
};

// Position (PID effort) controller gains of one joint, as in the course's
// al5d_position_controller.yaml: effort = P e + I int(e) + D de/dt, with the
// integral term clamped to +/- integral_clamp.
struct PidGains {
  double p = 0.0;
  double i = 0.0;
  double d = 0.0;
  double integral_clamp = 0.0;
};

// The parallel gripper. The course's command g (mm) moves each finger
// s(g) = (30 - g) / 45 * 30 mm towards the centre from its fully open
// position at +/- 23 mm (g = 30). Commands below the touching value squeeze
// harder; they do not move the fingers further once a block is held.
struct GripperModel {
  double command_min_mm = -15.0;
  double command_max_mm = 30.0;
  double open_half_width_m = 0.023;
  double finger_length_m = 0.040;
  // The pads' cross-section (the course gives none; the simulator's and the
  // planners' choice): thickness along x_E, width along y_E.
  double finger_thickness_m = 0.005;
  double finger_width_m = 0.016;
  double finger_mass_kg = 0.05;
  double finger_force_limit_N = 100.0;
  double friction_coefficient = 0.7;  // lower end of the course's 0.7..1.0
  PidGains gains{50.0, 0.0, 10.0, 0.0};

  // Finger travel towards the centre (m) for a command g (mm), unclamped.
  double FingerTravelM(double command_mm) const;
  // Half the distance between the finger pads (m) for a command g (mm).
  double HalfOpeningM(double command_mm) const;
};

struct LynxModel {
  std::array<DhRow, kNumArmJoints> dh;
  std::array<JointLimit, kNumArmJoints> limits;
  std::array<PidGains, kNumArmJoints> gains;
  double link_mass_kg = 0.3;
  double link_inertia_kg_m2 = 1e-3;  // on each principal axis
  // Each link's centre of mass in its own DH frame (m): the course gives the
  // masses, not where they sit; these are the centres of the simulator's
  // link boxes (the base servo, the upper arm and forearm at their middles,
  // the wrist, the palm). The fingers' centres sit finger_com_z_E_m along
  // z_E (their pads' middles), symmetric about the gripper axis.
  std::array<Eigen::Vector3d, kNumArmJoints> link_com_m;
  double finger_com_z_E_m = -0.015;
  GripperModel gripper;

  // The course's AL5D: DH table, limits and controller gains of docs/COURSE.md.
  static LynxModel Al5d();

  // Convenience accessors on the DH table (m).
  double base_height_m() const { return dh[0].d_m; }       // d1
  double upper_arm_length_m() const { return dh[1].a_m; }  // a2
  double forearm_length_m() const { return dh[2].a_m; }    // a3
  double wrist_to_tool_m() const { return dh[4].d_m; }     // d5

  JointVector lower_limits() const;
  JointVector upper_limits() const;
  JointVector velocity_limits() const;

  // True if every q_i is within [lower_i - tolerance, upper_i + tolerance].
  bool WithinLimits(const JointVector& q, double tolerance_rad = 0.0) const;

  // Checks the invariants the algorithms rely on (the structure of the course's DH
  // table, limits inside (-pi, pi], positive lengths). Returns false and says
  // why in *why if one fails.
  bool IsValid(std::string* why) const;
};

}  // namespace lynxstack
