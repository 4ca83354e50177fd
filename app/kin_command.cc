// lynxstack kin fk | ik: the arm's kinematics from the command line.

#include <CLI/CLI.hpp>
#include <iostream>
#include <nlohmann/json.hpp>
#include <vector>

#include "command.h"
#include "lynxstack/api/json.h"
#include "lynxstack/core/forward_kinematics.h"
#include "lynxstack/core/inverse_kinematics.h"

namespace lynxstack::app {

void RegisterKinCommand(CLI::App& app, Action& action) {
  CLI::App* kin = app.add_subcommand("kin", "Kinematics of the Lynx AL5D (base frame, SI)");
  kin->require_subcommand(1);

  CLI::App* fk =
      kin->add_subcommand("fk",
                          "Forward kinematics: prints the end-effector pose as JSON "
                          "{\"p\": [x, y, z], \"R\": [[r11, r12, r13], ...]} (m; R row-major, "
                          "its columns the gripper frame's axes)");
  auto q = std::make_shared<std::vector<double>>();
  fk->add_option("Q", *q, "joint positions q1..q5 (rad)")->required()->expected(5);
  fk->callback([&action, q] {
    JointVector qv;
    for (int i = 0; i < kNumArmJoints; ++i) qv[i] = (*q)[i];
    if (!qv.allFinite()) throw BadInput("kin fk: joint positions must be finite");
    action = [qv] {
      std::cout << api::PoseToJson(EndEffectorPose(LynxModel::Al5d(), qv)).dump() << "\n";
      return kExitOk;
    };
  });

  CLI::App* ik =
      kin->add_subcommand("ik",
                          "Inverse kinematics: prints {\"solutions\": [[q1..q5], ...], \"exact\": "
                          "true|false}, every solution within the joint limits, nearest to q = 0 "
                          "first; exact is false when the orientation had to be projected onto the "
                          "arm's reachable set; an empty list when nothing is reachable");
  auto pose = std::make_shared<std::vector<double>>();
  ik->add_option("X_Y_Z_R11_R12_R13_R21_R22_R23_R31_R32_R33", *pose,
                 "end-effector position (m) and rotation (row-major) in the base frame")
      ->required()
      ->expected(12);
  ik->callback([&action, pose] {
    action = [pose] {
      const std::vector<double>& v = *pose;
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      X.translation() << v[0], v[1], v[2];
      X.linear() << v[3], v[4], v[5], v[6], v[7], v[8], v[9], v[10], v[11];
      IkOptions options;
      options.rotation_tolerance = 1e-4;  // accept rotations printed to 4+ digits
      const IkResult result = SolveIk(LynxModel::Al5d(), X, options);
      if (result.status == IkStatus::kInvalidInput) {
        throw BadInput("kin ik: " + result.message +
                       " (R must be orthonormal to 1e-4 with det +1, all values finite)");
      }
      nlohmann::ordered_json solutions = nlohmann::ordered_json::array();
      for (const JointVector& q_sol : result.solutions) {
        solutions.push_back(api::ToJson(Eigen::VectorXd(q_sol)));
      }
      // "exact" says whether the orientation was matched; with no solution the
      // question is still answered for the (unreachable) position.
      const bool exact = result.orientation_error_rad <= options.exact_tolerance_rad;
      std::cout << nlohmann::ordered_json{{"solutions", solutions}, {"exact", exact}}.dump()
                << "\n";
      return kExitOk;
    };
  });
}

}  // namespace lynxstack::app
