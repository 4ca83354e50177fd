#pragma once

// What a policy remembers of the blocks: the latest sensed pose of each, when
// it was captured, and where that puts the block as this team sees the
// course (its own platforms, the turntable, its goal, its gripper). Built
// from Observations only; the simulator's truth is not reachable from here.

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "lynxstack/control/belief/arm_history.h"
#include "lynxstack/core/arm_io.h"
#include "lynxstack/core/course_world.h"
#include "lynxstack/core/lynx_model.h"

namespace lynxstack::control {

enum class BlockPlace {
  kOwnStaticA,
  kOwnStaticB,
  kTurntable,
  kOwnGoal,    // inside the own goal's scoring box (z > 40 mm)
  kHeld,       // between the own fingers
  kElsewhere,  // anywhere else in play (the opponent's side, in the air, ...)
  kGone,       // fell out of play, or not seen for longer than gone_after_s
};

const char* ToString(BlockPlace place);

struct RememberedBlock {
  std::string name;
  BlockKind kind = BlockKind::kStatic;
  std::optional<Team> owner;  // static blocks only
  BlockSample latest;         // world frame
  BlockPlace place = BlockPlace::kElsewhere;
  // Pose in the own base frame.
  Eigen::Isometry3d X_BC = Eigen::Isometry3d::Identity();
  // The block's pose in the own gripper frame E when it was captured (from
  // the arm's measured configuration at the capture time).
  Eigen::Isometry3d X_EC = Eigen::Isometry3d::Identity();
  // Averages over the samples since the block last moved: its centre in B
  // while it rests (on a platform or the tower), its centre in E while held.
  // A sample more than BlockMemoryOptions::still_tolerance_m from the
  // average restarts it. Sensing noise averages out (1 mm a sample on the
  // camera preset).
  Eigen::Vector3d p_B_mean = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_E_mean = Eigen::Vector3d::Zero();
  int samples_in_mean_B = 0;
  int samples_in_mean_E = 0;
  // Consecutive samples that put the block somewhere other than `place`
  // (BlockMemory::confirm_samples() of them move it).
  int samples_against_place = 0;
  // Whether the white face (the block's +z) points up (world z > 0.9).
  bool white_up() const { return latest.X_WB.linear()(2, 2) > 0.9; }
};

struct BlockMemoryOptions {
  double gone_after_s = 1.0;         // unseen this long: gone
  double held_distance_m = 0.015;    // centre this close to the gripper centre: held
  double platform_margin_m = 0.005;  // beyond a plate's edge and still on it
  // Resting blocks: samples within 3 mm of the mean join it, the last 25
  // (1.3 mm a sample on the camera preset, 0.25 mm averaged). Held blocks
  // settle between the fingers after a grasp (they centre themselves as the
  // pads equalise their squeeze, millimetres over a fraction of a second):
  // a short mean of the last 6 within 1.5 mm follows that.
  double still_tolerance_m = 0.003;
  int max_samples_in_mean = 25;
  double held_still_tolerance_m = 0.0015;
  int max_samples_in_held_mean = 6;
  // The sensing's position noise these numbers are for (standard deviation
  // per axis; the camera preset's). When the sensing is noisier
  // (BlockMemory::set_position_sigma_m), the tolerances grow with the
  // noise, the means lengthen to keep their standard error (up to the
  // caps), and a block changes place only on several samples in a row.
  double position_sigma_m = 0.001;
  int max_noisy_samples_in_mean = 100;
  int max_noisy_samples_in_held_mean = 30;
};

// A block held in the gripper: its pose in E, measured after the lift.
struct HeldBlock {
  std::string name;
  Eigen::Isometry3d X_EC = Eigen::Isometry3d::Identity();
};

// Whether a frame captured at or after since_s shows the block between the
// own fingers (BlockPlace::kHeld) with its centre higher than min_z_m (base
// frame, which shares the world's z); if so and `held` is given, it gets the
// block's pose in the gripper (the rotation sensed, the offset averaged).
bool SeenHeldAbove(const RememberedBlock& b, double since_s, double min_z_m, HeldBlock* held);

class BlockMemory {
 public:
  explicit BlockMemory(Team team, const BlockMemoryOptions& options = {});

  // Takes the observation's samples, then classifies every block seen so
  // far. `history` has the own arm's measured configurations (the gripper's
  // pose at each sample's capture time); gripper_closed says whether the
  // gripper is commanded closed.
  void Update(const Observation& o, const LynxModel& model, const ArmHistory& history,
              bool gripper_closed);

  const std::vector<RememberedBlock>& blocks() const { return blocks_; }
  const RememberedBlock* Find(const std::string& name) const;
  Team team() const { return team_; }
  const Eigen::Isometry3d& X_BW() const { return X_BW_; }

  // The position noise to allow for (standard deviation per axis, m): the
  // policy passes on what its turntable tracker measured. Below
  // options.position_sigma_m it changes nothing, so that at the nominal
  // noise the memory behaves exactly as it was tuned.
  void set_position_sigma_m(double sigma_m);
  // sigma / options.position_sigma_m, at least 1.
  double noise_ratio() const { return noise_ratio_; }
  // Samples in a row that must agree before a block changes place:
  // ceil(noise_ratio()), so 1 at the nominal noise.
  int confirm_samples() const { return confirm_samples_; }
  // Where a resting block's centre is, for a check against a target (own
  // base frame): at the nominal noise its latest sample; noisier, the mean
  // of its samples since it came to rest once that has noise_ratio()^2 of
  // them (the nominal sample's standard error), else nullopt.
  std::optional<Eigen::Vector3d> RestingCentreB(const RememberedBlock& b) const;

 private:
  BlockPlace Classify(const RememberedBlock& b, double t_s, bool gripper_closed) const;
  // A tolerance of the nominal noise, grown with the noise: the larger of
  // nominal_m and k standard deviations.
  double AtLeastSigmas(double nominal_m, double k) const;
  // A tolerance of the nominal noise that grows by k standard deviations of
  // the noise in excess of the nominal: nominal_m + k (sigma - nominal).
  double GrownWithNoise(double nominal_m, double k) const;

  Team team_;
  BlockMemoryOptions options_;
  double sigma_m_;
  double noise_ratio_ = 1.0;
  int confirm_samples_ = 1;
  Eigen::Isometry3d X_BW_;
  std::vector<RememberedBlock> blocks_;
};

}  // namespace lynxstack::control
