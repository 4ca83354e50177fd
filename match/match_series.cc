#include "lynxstack/match/match_series.h"

#include <algorithm>
#include <cmath>

namespace lynxstack::match {
namespace {

TeamSummary SummariseTeam(Team team, const MatchResult& r) {
  const TeamScore& s = r.score.team(team);
  TeamSummary t;
  t.score = s.score;
  t.blocks = s.num_blocks;
  t.dynamic_blocks = s.num_dynamic;
  t.static_blocks = s.num_blocks - s.num_dynamic;
  t.white_up = s.side_bonus_sum;
  t.max_altitude_mm = s.max_altitude_mm;
  t.script = r.team(team).script;
  t.stats = r.team(team).stats;
  t.guard = r.team(team).guard;
  for (double ms : r.team(team).controller_ms) t.controller_s += 1e-3 * ms;
  // Standing: the goal's blocks form straight stacks (every centre within
  // 5 mm of a layer's height, on the plate or within half an edge of a
  // block one layer below), no more of them than the policy began towers.
  std::vector<Eigen::Vector3d> p;
  for (std::size_t i = 0; i < r.score.blocks.size(); ++i) {
    if (r.score.blocks[i].scored_for == team) p.push_back(r.final_blocks[i].X_WB.translation());
  }
  std::sort(p.begin(), p.end(),
            [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return a.z() < b.z(); });
  const double plate = FindPlatform(PlatformKind::kGoal, team).top_center_W.z();
  const double edge = course::kBlockEdgeM;
  std::vector<long> layer(p.size());
  int stacks = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    layer[k] = std::lround((p[k].z() - plate - 0.5 * edge) / edge);
    if (std::abs(p[k].z() - (plate + edge * (0.5 + double(layer[k])))) > 0.005)
      t.tower_standing = false;
    if (layer[k] == 0) {
      ++stacks;
      continue;
    }
    bool supported = false;
    for (std::size_t j = 0; j < k; ++j) {
      supported |= layer[j] == layer[k] - 1 && (p[j] - p[k]).head<2>().norm() < 0.5 * edge;
    }
    if (!supported) t.tower_standing = false;
  }
  if (stacks > 1 + t.stats.towers_started) t.tower_standing = false;
  for (const BlockState& b : r.final_blocks) {
    for (const PlatformKind kind : {PlatformKind::kStaticA, PlatformKind::kStaticB}) {
      const Eigen::Vector3d d = b.X_WB.translation() - FindPlatform(kind, team).top_center_W;
      t.blocks_left_on_platforms += std::abs(d.x()) < 0.5 * course::kPlatformSizeM &&
                                    std::abs(d.y()) < 0.5 * course::kPlatformSizeM && d.z() > 0.0 &&
                                    d.z() < 0.1;
    }
  }
  for (std::size_t k = 0; k < t.stats.skills.size(); ++k) {
    const control::SkillRecord& rec = t.stats.skills[k];
    if (rec.succeeded && (rec.skill == "place" || rec.skill == "seed_stack"))
      t.last_place_s = rec.t_end_s;
    if (k > 0)
      t.longest_idle_s = std::max(t.longest_idle_s, rec.t_start_s - t.stats.skills[k - 1].t_end_s);
  }
  return t;
}

}  // namespace

MatchSummary Summarise(std::uint64_t seed, const MatchResult& r) {
  MatchSummary m;
  m.seed = seed;
  m.red = SummariseTeam(Team::kRed, r);
  m.blue = SummariseTeam(Team::kBlue, r);
  m.winner = r.score.winner;
  for (const sim::SimEvent& e : r.events) {
    m.arm_contacts += e.kind == sim::SimEventKind::kArmContact;
    m.out_of_play += e.kind == sim::SimEventKind::kOutOfPlay;
  }
  m.wall_time_s = r.wall_time_s;
  return m;
}

std::vector<MatchSummary> PlayMatches(MatchOptions options, std::uint64_t first, std::uint64_t last,
                                      bool idle_too) {
  std::vector<MatchSummary> out;
  for (std::uint64_t seed = first; seed <= last; ++seed) {
    options.seed = seed;
    out.push_back(Summarise(seed, PlayMatch(options)));
    if (idle_too) {
      MatchOptions idle = options;
      idle.red = idle.blue = PolicyKind::kNone;
      idle.red_options = idle.blue_options = {};
      idle.replay_path.clear();
      out.back().idle_wall_time_s = PlayMatch(idle).wall_time_s;
    }
  }
  return out;
}

}  // namespace lynxstack::match
