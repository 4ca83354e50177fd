#include "lynxstack/control/skills/nudge.h"

#include <algorithm>
#include <cmath>

#include "lynxstack/core/course_world.h"
#include "lynxstack/ocp/finger_clearance.h"

namespace lynxstack::control {
namespace {

Eigen::Vector2d Heading(double yaw_rad) { return {std::cos(yaw_rad), std::sin(yaw_rad)}; }

// The untracked blocks, then the tracked ones at t, world frame (the yaws
// not wrapped: a heading built on one stays a face normal as the table
// turns).
std::vector<TableBlock> BlocksAt(const estimators::TurntableEstimate& e, double t_s,
                                 const std::vector<TableBlock>& untracked) {
  std::vector<TableBlock> blocks = untracked;
  for (const estimators::BlockTrack& track : e.tracks) {
    blocks.push_back({track.name, e.Position(track, t_s).head<2>(), e.Motion(track).Yaw(t_s)});
  }
  return blocks;
}

int CountGraspable(const GripperModel& gripper, double half_opening_m,
                   const std::vector<TableBlock>& blocks, double margin_m) {
  int n = 0;
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    n += HasClearFace(gripper, half_opening_m, blocks, i, margin_m) ? 1 : 0;
  }
  return n;
}

}  // namespace

bool HasClearFace(const GripperModel& gripper, double half_opening_m,
                  const std::vector<TableBlock>& blocks, std::size_t i, double margin_m) {
  const TableBlock& b = blocks[i];
  for (const double psi : {b.yaw_rad, b.yaw_rad + M_PI / 2}) {
    bool clear = true;
    for (std::size_t j = 0; j < blocks.size() && clear; ++j) {
      clear = j == i || ocp::FingerClearanceToCube(gripper, half_opening_m, b.p_W, psi,
                                                   blocks[j].p_W, blocks[j].yaw_rad) >= margin_m;
    }
    if (clear) return true;
  }
  return false;
}

std::vector<TableBlock> AfterPush(const std::vector<TableBlock>& start, std::size_t i,
                                  const Eigen::Vector2d& u, double d, int* carried) {
  // A block is met where one more step of the pusher's would overlap it by
  // more than kOverlapM (a block the pushed one slides along, touching,
  // is not met); it then moves by what is left. Each block moves by the
  // most any pusher leaves it (re-queued when that grows).
  constexpr double kOverlapM = 0.0001, kStepM = 0.0005;
  std::vector<double> moved(start.size(), 0.0);
  moved[i] = d;
  std::vector<std::size_t> front = {i};
  while (!front.empty()) {
    const std::size_t m = front.back();
    front.pop_back();
    const TableBlock& b = start[m];
    const int steps = int(std::ceil(moved[m] / kStepM));
    for (std::size_t j = 0; j < start.size(); ++j) {
      if (j == m || j == i) continue;
      for (int k = 0; k < steps; ++k) {
        const double s_next = moved[m] * (k + 1) / steps;
        if (ocp::CubeToCubeClearance(b.p_W + s_next * u, b.yaw_rad, start[j].p_W,
                                     start[j].yaw_rad) < -kOverlapM) {
          const double left = moved[m] * (steps - k) / steps;
          if (left > moved[j] + 1e-12) {
            moved[j] = left;
            front.push_back(j);
          }
          break;
        }
      }
    }
  }
  std::vector<TableBlock> after = start;
  if (carried != nullptr) *carried = 0;
  for (std::size_t j = 0; j < start.size(); ++j) {
    if (moved[j] <= 0.0) continue;
    after[j].p_W += moved[j] * u;
    if (carried != nullptr && j != i) ++*carried;
  }
  return after;
}

std::vector<std::string> GraspableBlocks(const GripperModel& gripper, double half_opening_m,
                                         const estimators::TurntableEstimate& estimate, double t_s,
                                         const std::vector<TableBlock>& untracked) {
  const std::vector<TableBlock> blocks = BlocksAt(estimate, t_s, untracked);
  std::vector<std::string> graspable;
  for (std::size_t i = untracked.size(); i < blocks.size(); ++i) {
    if (HasClearFace(gripper, half_opening_m, blocks, i, ocp::kFingerClearanceMarginM)) {
      graspable.push_back(blocks[i].name);
    }
  }
  return graspable;
}

Eigen::Vector2d PushContactPoint(const GripperModel& gripper, const NudgeOptions& options,
                                 const Eigen::Vector2d& p, const Eigen::Vector2d& u) {
  const double finger_outside =
      gripper.HalfOpeningM(options.closed_mm) + gripper.finger_thickness_m;
  return p - (0.5 * course::kBlockEdgeM + finger_outside) * u;
}

std::optional<Nudge> ChooseNudge(const GripperModel& gripper, double grasp_half_opening_m,
                                 const estimators::TurntableEstimate& estimate, double t_s,
                                 const std::vector<std::string>& pushable,
                                 const std::vector<TableBlock>& untracked,
                                 const NudgeOptions& options) {
  const std::vector<TableBlock> blocks = BlocksAt(estimate, t_s, untracked);
  const int before = CountGraspable(gripper, grasp_half_opening_m, blocks, options.grasp_margin_m);
  const double closed_half_opening = gripper.HalfOpeningM(options.closed_mm);
  std::optional<Nudge> best;
  for (std::size_t i = untracked.size(); i < blocks.size(); ++i) {
    const TableBlock& b = blocks[i];
    if (std::find(pushable.begin(), pushable.end(), b.name) == pushable.end()) continue;
    for (int face = 0; face < 4; ++face) {
      const double psi = b.yaw_rad + face * M_PI / 2;
      const Eigen::Vector2d u = Heading(psi);
      for (const double d : options.distances_m) {
        const Eigen::Vector2d p_end = b.p_W + d * u;
        // The pushed block, and every block it meets on the way, carried
        // the rest of the way (a chain; turns in the contacts neglected).
        int carried = 0;
        const std::vector<TableBlock> after = AfterPush(blocks, i, u, d, &carried);
        bool ok = true;
        for (std::size_t j = 0; j < after.size(); ++j) {
          const bool moved = j == i || (after[j].p_W - blocks[j].p_W).squaredNorm() > 0.0;
          ok = ok &&
               (!moved || (after[j].p_W - estimate.center_m).norm() <= options.max_radius_m + 1e-9);
        }
        // The closed fingers from the standoff to the push's end, sampled
        // every 2 mm, against the other blocks where they stand.
        const Eigen::Vector2d g0 =
            PushContactPoint(gripper, options, b.p_W, u) - options.standoff_m * u;
        const Eigen::Vector2d g1 = PushContactPoint(gripper, options, p_end, u);
        const int n = 1 + int(std::ceil((g1 - g0).norm() / 0.002));
        for (int k = 0; k <= n && ok; ++k) {
          const Eigen::Vector2d g = g0 + (double(k) / n) * (g1 - g0);
          for (std::size_t j = 0; j < blocks.size() && ok; ++j) {
            if (j == i) continue;
            ok = ocp::FingerClearanceToCube(gripper, closed_half_opening, g, psi, blocks[j].p_W,
                                            blocks[j].yaw_rad) >= ocp::kFingerClearanceMarginM;
          }
        }
        if (!ok) continue;
        const int graspable =
            CountGraspable(gripper, grasp_half_opening_m, after, options.grasp_margin_m);
        if (graspable <= before) continue;
        // The most blocks freed, then the fewest carried, then the shortest.
        if (!best || graspable > best->graspable_after ||
            (graspable == best->graspable_after &&
             (carried < best->carried || (carried == best->carried && d < best->distance_m)))) {
          best = Nudge{b.name, psi, t_s, d, before, graspable, carried};
        }
      }
    }
  }
  return best;
}

}  // namespace lynxstack::control
