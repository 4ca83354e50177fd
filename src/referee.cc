#include "lynxstack/core/referee.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

namespace lynxstack {
namespace {

constexpr double kGoalFloorMm = 40.0;

}  // namespace

bool InGoalBox(Team team, const Eigen::Vector3d& p_mm) {
  const double sign = team == Team::kBlue ? 1.0 : -1.0;
  const double x = sign * p_mm.x(), y = sign * p_mm.y();
  return x > 50.0 && x < 150.0 && y > 450.0 && y < 550.0 && p_mm.z() > kGoalFloorMm;
}

namespace {

// Heights of the lowest and highest corners of a cube (m).
std::pair<double, double> CornerHeightRange(const Eigen::Isometry3d& X_WB) {
  // A corner is c + R (+/-h, +/-h, +/-h); its z is c_z + h sum_i +/-R(2, i).
  const double h = 0.5 * course::kBlockEdgeM;
  const double reach = h * X_WB.linear().row(2).cwiseAbs().sum();
  const double cz = X_WB.translation().z();
  return {cz - reach, cz + reach};
}

// Which blocks rest, directly or through a chain of blocks, on `team`'s goal
// plate. Breadth-first from the plate upwards.
std::vector<bool> SupportedByGoal(const std::vector<BlockState>& blocks, Team team,
                                  double gap_tolerance_m) {
  const Platform& goal = FindPlatform(PlatformKind::kGoal, team);
  const double half = 0.5 * course::kPlatformSizeM;
  const std::size_t n = blocks.size();
  std::vector<bool> supported(n, false);
  std::vector<std::size_t> frontier;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d c = blocks[i].X_WB.translation();
    const Eigen::Vector2d d = c.head<2>() - goal.top_center_W.head<2>();
    const double bottom = CornerHeightRange(blocks[i].X_WB).first;
    if (std::abs(d.x()) <= half && std::abs(d.y()) <= half &&
        std::abs(bottom - goal.top_center_W.z()) <= gap_tolerance_m) {
      supported[i] = true;
      frontier.push_back(i);
    }
  }
  while (!frontier.empty()) {
    const std::size_t j = frontier.back();
    frontier.pop_back();
    const double top_j = CornerHeightRange(blocks[j].X_WB).second;
    for (std::size_t i = 0; i < n; ++i) {
      if (supported[i]) continue;
      const double bottom_i = CornerHeightRange(blocks[i].X_WB).first;
      const double horizontal =
          (blocks[i].X_WB.translation() - blocks[j].X_WB.translation()).head<2>().norm();
      if (std::abs(bottom_i - top_j) <= gap_tolerance_m && horizontal < course::kBlockEdgeM) {
        supported[i] = true;
        frontier.push_back(i);
      }
    }
  }
  return supported;
}

}  // namespace

const char* ToString(Winner winner) {
  switch (winner) {
    case Winner::kRed:
      return "red";
    case Winner::kBlue:
      return "blue";
    case Winner::kTie:
      return "tie";
  }
  return "unknown";
}

const char* ToString(DecidedBy decided_by) {
  switch (decided_by) {
    case DecidedBy::kScore:
      return "score";
    case DecidedBy::kMaxAltitude:
      return "max_altitude";
    case DecidedBy::kNumDynamic:
      return "num_dynamic";
    case DecidedBy::kSideBonusSum:
      return "side_bonus_sum";
    case DecidedBy::kTie:
      return "tie";
  }
  return "unknown";
}

const char* ToString(ScoringRule rule) { return rule == ScoringRule::kCode ? "code" : "supported"; }

BlockScore ScoreBlock(const BlockState& block) {
  const std::optional<BlockIdentity> id = ParseBlockName(block.name);
  if (!id) throw std::invalid_argument("unknown block name '" + block.name + "'");
  BlockScore s;
  s.name = block.name;
  s.kind = id->kind;
  s.value = id->kind == BlockKind::kStatic ? 1 : 3;
  const double z_mm = block.X_WB.translation().z() * 1e3;
  // std::round rounds half away from zero, as Python 2's round did. Any
  // finite height is scored: beyond 10 km up or down (no block of a match
  // is there; a state file may say so) the layer count is held at 1e6, so
  // that it and the points stay within an int.
  constexpr double kMaxLayers = 1e6;
  s.altitude_mm =
      10 * int(std::clamp(std::round((z_mm - kGoalFloorMm) / 10.0), -kMaxLayers, kMaxLayers));
  s.side_bonus = block.X_WB.linear()(2, 2) > 0.9 ? 1 : 0;
  s.points = s.value * (1 + s.altitude_mm / 10 + s.side_bonus);
  return s;
}

MatchScore ScoreMatch(const std::vector<BlockState>& blocks, const RefereeOptions& options) {
  std::set<std::string> seen;
  for (const BlockState& b : blocks) {
    if (!seen.insert(b.name).second) {
      throw std::invalid_argument("block '" + b.name + "' appears twice");
    }
  }
  MatchScore match;
  match.rule = options.rule;
  std::vector<bool> supported_red, supported_blue;
  if (options.rule == ScoringRule::kSupported) {
    supported_red = SupportedByGoal(blocks, Team::kRed, options.support_gap_tolerance_m);
    supported_blue = SupportedByGoal(blocks, Team::kBlue, options.support_gap_tolerance_m);
  }
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    BlockScore s = ScoreBlock(blocks[i]);
    const Eigen::Vector3d p_mm = blocks[i].X_WB.translation() * 1e3;
    // The code tests red's box first; the boxes are disjoint anyway.
    for (const Team team : {Team::kRed, Team::kBlue}) {
      if (!InGoalBox(team, p_mm)) continue;
      s.in_goal_box = true;
      if (options.rule == ScoringRule::kSupported) {
        s.supported = team == Team::kRed ? supported_red[i] : supported_blue[i];
        if (!s.supported) break;
      }
      s.scored_for = team;
      TeamScore& t = team == Team::kRed ? match.red : match.blue;
      t.score += s.points;
      t.max_altitude_mm = std::max(t.max_altitude_mm, s.altitude_mm);
      t.side_bonus_sum += s.side_bonus;
      t.num_dynamic += s.kind == BlockKind::kDynamic ? 1 : 0;
      t.num_blocks += 1;
      break;
    }
    match.blocks.push_back(s);
  }

  const auto decide = [&match](int red, int blue, DecidedBy by) {
    if (red == blue) return false;
    match.winner = red > blue ? Winner::kRed : Winner::kBlue;
    match.decided_by = by;
    return true;
  };
  const TeamScore &r = match.red, &b = match.blue;
  if (!decide(r.score, b.score, DecidedBy::kScore) &&
      !decide(r.max_altitude_mm, b.max_altitude_mm, DecidedBy::kMaxAltitude) &&
      !decide(r.num_dynamic, b.num_dynamic, DecidedBy::kNumDynamic) &&
      !decide(r.side_bonus_sum, b.side_bonus_sum, DecidedBy::kSideBonusSum)) {
    match.winner = Winner::kTie;
    match.decided_by = DecidedBy::kTie;
  }
  return match;
}

}  // namespace lynxstack
