#include "lynxstack/team/reply.h"

#include <cmath>
#include <vector>

#include "lynxstack/core/forward_kinematics.h"

namespace lynxstack::team {
namespace {

double Round3(double v) { return std::round(v * 1000.0) / 1000.0; }

ReplyJson VectorJson(const CourseVector& v) {
  return ReplyJson(std::vector<double>(v.begin(), v.end()));
}

ReplyJson MatrixJson(const Eigen::Matrix4d& m) {
  ReplyJson rows = ReplyJson::array();
  for (int r = 0; r < 4; ++r) rows.push_back({m(r, 0), m(r, 1), m(r, 2), m(r, 3)});
  return rows;
}

}  // namespace

ReplyJson OkReply(double t_s) { return {{"ok", true}, {"t", t_s}}; }

ReplyJson RefusalReply(double t_s, const std::string& error) {
  return ReplyJson{{"ok", false}, {"t", t_s}, {"error", error}};
}

void AddArmState(const std::pair<CourseVector, CourseVector>* state, ReplyJson* reply) {
  ReplyJson pos = ReplyJson::array(), vel = ReplyJson::array();
  if (state != nullptr) {
    pos = VectorJson(state->first);
    vel = VectorJson(state->second);
  }
  (*reply)["pos"] = pos;
  (*reply)["vel"] = vel;
}

void AddObjectState(const CourseObjectState& s, ReplyJson* reply) {
  ReplyJson poses = ReplyJson::array(), twists = ReplyJson::array();
  for (std::size_t i = 0; i < s.names.size(); ++i) {
    poses.push_back(MatrixJson(s.poses_mm[i]));
    twists.push_back(std::vector<double>(s.twists[i].data(), s.twists[i].data() + 6));
  }
  (*reply)["names"] = s.names;
  (*reply)["poses"] = poses;
  (*reply)["twists"] = twists;
}

void AddFramePoses(Team team, const JointVector* q, ReplyJson* reply) {
  ReplyJson poses = ReplyJson::array();
  if (q != nullptr) {
    const LynxFramePoses frames = ForwardKinematicsAllFrames(LynxModel::Al5d(), *q);
    for (const Eigen::Isometry3d& X_BF : frames.X_BF) {
      Eigen::Matrix4d T = (X_WBase(team) * X_BF).matrix();
      T.topRightCorner<3, 1>() *= 1e3;
      poses.push_back(MatrixJson(T.unaryExpr([](double v) { return Round3(v); })));
    }
  }
  (*reply)["poses"] = poses;
}

}  // namespace lynxstack::team
