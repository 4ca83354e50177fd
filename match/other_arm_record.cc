#include "lynxstack/match/other_arm_record.h"

#include <algorithm>

#include "lynxstack/core/forward_kinematics.h"
#include "lynxstack/match/match_session.h"

namespace lynxstack::match {

std::vector<Eigen::Vector3d> OtherArmGoals(const Observation& o,
                                           std::vector<BlockSample>* last_seen_W) {
  for (const BlockSample& s : o.blocks) {
    auto it = std::find_if(last_seen_W->begin(), last_seen_W->end(),
                           [&s](const BlockSample& b) { return b.name == s.name; });
    if (it == last_seen_W->end()) {
      last_seen_W->push_back(s);
    } else if (s.capture_time_s >= it->capture_time_s) {
      *it = s;
    }
  }
  const Eigen::Isometry3d X_BW = X_WBase(o.team).inverse();
  std::vector<Eigen::Vector3d> goals_B;
  for (const BlockSample& b : *last_seen_W) goals_B.push_back(X_BW * b.X_WB.translation());
  goals_B.push_back(EndEffectorPose(LynxModel::Al5d(), o.own.q).translation());
  return goals_B;
}

std::vector<control::ForecastTick> RecordOtherArm(const MatchOptions& options, Team own) {
  SessionOptions so;
  so.match = options;
  MatchSession session(so);
  std::vector<control::ForecastTick> ticks;
  std::vector<BlockSample> seen;
  std::string why;
  while (!session.over()) {
    const Observation& o = session.observation(own);
    ticks.push_back({o.t_s, o.opponent, OtherArmGoals(o, &seen),
                     EndEffectorPose(LynxModel::Al5d(), o.own.q).translation()});
    if (!session.Step(std::nullopt, std::nullopt, &why)) break;
  }
  session.Finish();
  return ticks;
}

}  // namespace lynxstack::match
