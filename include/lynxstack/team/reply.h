#pragma once

// lynxstack's replies to a team script (request.h has the requests): one
// line of JSON each, {"ok": true, "t": match time, ...what was asked} or
// {"ok": false, "t", "error"}, in the course's units (mm, rad, 4 x 4 poses
// as nested rows). docs/TEAM_SCRIPTS.md lists every reply. What a reply
// holds comes from the tick's observation only (course_state.h).

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>

#include "lynxstack/core/course_setpoints.h"
#include "lynxstack/core/course_state.h"
#include "lynxstack/core/course_world.h"
#include "lynxstack/core/lynx_model.h"

namespace lynxstack::team {

using ReplyJson = nlohmann::ordered_json;

// {"ok": true, "t": t_s}: what every reply begins with.
ReplyJson OkReply(double t_s);
// {"ok": false, "t": t_s, "error": error}.
ReplyJson RefusalReply(double t_s, const std::string& error);

// get_state()'s and get_opponent_state()'s fields: "pos" and "vel", the
// course's rounded 6-vectors (empty lists before the start).
void AddArmState(const std::pair<CourseVector, CourseVector>* state, ReplyJson* reply);
// get_object_state()'s: "names", "poses" (4 x 4, mm), "twists" (6 each).
void AddObjectState(const CourseObjectState& state, ReplyJson* reply);
// get_poses()'s: "poses", each frame of the arm at q in the world (4 x 4,
// mm, rounded to 3 decimals as the course did); none without q.
void AddFramePoses(Team team, const JointVector* q, ReplyJson* reply);

}  // namespace lynxstack::team
