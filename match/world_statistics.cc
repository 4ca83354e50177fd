#include "lynxstack/match/world_statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lynxstack::match {
namespace {

int ArmIndex(const std::string& arm) { return arm == "red" ? 0 : 1; }
Team TeamOf(int arm) { return arm == 0 ? Team::kRed : Team::kBlue; }

double Z(const BlockState& b) { return b.X_WB.translation().z(); }

// On the turntable: its centre over the table's disc, its bottom near the top.
bool OnTurntable(const BlockState& b) {
  const Eigen::Vector3d p = b.X_WB.translation();
  return p.head<2>().norm() < course::kTurntableRadiusM &&
         std::abs(p.z() - course::kTurntableTopZM - 0.5 * course::kBlockEdgeM) <
             0.5 * course::kBlockEdgeM;
}

}  // namespace

void WorldTally::OnGrasp(int arm, std::size_t block, double t_s,
                         const std::vector<BlockState>& blocks) {
  Hold h;
  h.arm = arm;
  h.block = block;
  h.z0_m = Z(blocks[block]);
  h.on_turntable = OnTurntable(blocks[block]);
  for (Hold& other : holds_) {
    if (other.block != block || other.judged) continue;
    if (other.arm == arm && other.released_s) {
      if (t_s - *other.released_s <= kWorldFlickerS) {  // a contact lost for an instant
        other.released_s.reset();
        return;
      }
      other.judged = true;  // taken up again before it settled: neither dropped nor placed
    } else if (other.arm != arm && !other.released_s) {
      // From the other's fingers: its lift counts from where the other took it.
      h.z0_m = std::min(h.z0_m, other.z0_m);
      h.on_turntable = other.on_turntable;
    }
  }
  holds_.push_back(h);
}

bool WorldTally::HeldByOther(const Hold& hold) const {
  for (const Hold& h : holds_) {
    if (h.block == hold.block && h.arm != hold.arm && !h.judged && !h.released_s) return true;
  }
  return false;
}

void WorldTally::Judge(Hold& h, const std::vector<BlockState>& blocks,
                       const std::vector<std::array<double, 2>>& touches) {
  h.judged = true;
  if (!h.lifted) return;
  if (touches[h.block][std::size_t(1 - h.arm)] >= *h.released_s) return;  // the other arm's
  WorldStatistics& s = stats_[std::size_t(h.arm)];
  const bool dropped = h.z_released_m - h.z_min_after_m > kWorldDropM;
  const bool in_goal = InGoalBox(TeamOf(h.arm), blocks[h.block].X_WB.translation() * 1e3);
  if (dropped) ++s.drops;
  if (!dropped && in_goal) ++s.goal_places;
  if (in_goal) last_in_goal_s_[std::size_t(h.arm)][h.block] = *h.released_s;
}

void WorldTally::Update(const sim::CourseSim& world) {
  const std::vector<BlockState> blocks = world.TrueBlockStates();
  const std::vector<std::array<double, 2>> touches = world.LastArmTouches();
  if (names_.empty()) {
    for (const BlockState& b : blocks) names_.push_back(b.name);
    for (auto& places : last_in_goal_s_) places.assign(blocks.size(), std::nullopt);
    knocked_s_.assign(blocks.size(), -std::numeric_limits<double>::infinity());
  }
  const auto index = [&](const std::string& name) {
    return std::size_t(std::find(names_.begin(), names_.end(), name) - names_.begin());
  };
  const std::vector<sim::SimEvent>& events = world.events();
  for (; events_seen_ < events.size(); ++events_seen_) {
    const sim::SimEvent& e = events[events_seen_];
    switch (e.kind) {
      case sim::SimEventKind::kGrasp:
        OnGrasp(ArmIndex(e.arm), index(e.block), e.t_s, blocks);
        break;
      case sim::SimEventKind::kRelease:
        for (Hold& h : holds_) {
          if (h.arm == ArmIndex(e.arm) && h.block == index(e.block) && !h.judged && !h.released_s) {
            h.released_s = e.t_s;
            h.z_released_m = h.z_min_after_m = Z(blocks[h.block]);
          }
        }
        break;
      case sim::SimEventKind::kArmContact:
        for (WorldStatistics& s : stats_) ++s.arm_contacts;
        break;
      case sim::SimEventKind::kOutOfPlay: {
        const std::size_t i = index(e.block);
        const std::size_t last = touches[i][0] >= touches[i][1] ? 0 : 1;
        const double t_touch = touches[i][last];
        if (e.t_s - t_touch <= kWorldKnockWindowS && t_touch > knocked_s_[i]) {
          ++stats_[last].knocked_out;
        }
        break;
      }
      case sim::SimEventKind::kKnock:
        knocked_s_[index(e.block)] = e.t_s;
        break;
    }
  }
  const double t = world.time_s();
  for (Hold& h : holds_) {
    if (h.judged) continue;
    const double z = Z(blocks[h.block]);
    if (!h.released_s) {
      if (!h.lifted && z - h.z0_m > kWorldLiftM && !HeldByOther(h)) {
        h.lifted = true;
        WorldStatistics& s = stats_[std::size_t(h.arm)];
        ++s.grasps;
        if (h.on_turntable) ++s.turntable_grasps;
      }
      continue;
    }
    h.z_min_after_m = std::min(h.z_min_after_m, z);
    if (!h.lifted ? t - *h.released_s > kWorldFlickerS : t - *h.released_s >= kWorldSettleS) {
      Judge(h, blocks, touches);
    }
  }
  // A scoring block's time is its last let-go into the goal box while it
  // stays there.
  for (std::size_t arm = 0; arm < 2; ++arm) {
    for (std::size_t i = 0; i < blocks.size(); ++i) {
      if (last_in_goal_s_[arm][i] &&
          !InGoalBox(TeamOf(int(arm)), blocks[i].X_WB.translation() * 1e3)) {
        last_in_goal_s_[arm][i].reset();
      }
    }
  }
  blocks_ = blocks;
  touches_ = touches;
}

WorldStatistics WorldTally::Result(Team team, const MatchScore& score) const {
  // The holds let go but not yet judged are judged on the world now.
  WorldTally now = *this;
  for (Hold& h : now.holds_) {
    if (!h.judged && h.released_s) now.Judge(h, now.blocks_, now.touches_);
  }
  const std::size_t arm = team == Team::kRed ? 0 : 1;
  WorldStatistics s = now.stats_[arm];
  for (const BlockScore& b : score.blocks) {
    if (b.scored_for != team) continue;
    const std::size_t i =
        std::size_t(std::find(names_.begin(), names_.end(), b.name) - names_.begin());
    s.scoring.push_back(
        {b.name, i < names_.size() ? now.last_in_goal_s_[arm][i] : std::optional<double>()});
  }
  return s;
}

}  // namespace lynxstack::match
