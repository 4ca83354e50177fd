#pragma once

// One request from a team script to lynxstack, as it comes over the channel:
// a line of JSON, {"op": NAME, ...}. The stand-ins in team/python send
// them; docs/TEAM_SCRIPTS.md lists every one with its reply. Parsing checks
// everything a request carries, so what leaves the parser is well formed
// (a 6-vector has six entries; a null entry, the stand-ins' encoding of a
// non-finite number, becomes NaN for the command guard to hold).

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace lynxstack::team {

enum class Op {
  kHello,             // the launcher, once: {"color": "red"|"blue"}
  kArm,               // ArmController(color): {"color"}
  kGetState,          // get_state()
  kGetOpponentState,  // get_opponent_state()
  kGetObjectState,    // get_object_state()
  kGetPoses,          // get_poses()
  kIsCollided,        // is_collided()
  kSetPos,            // set_pos(q6): {"q": [6 numbers]}
  kCommand,           // command(q6): {"q": [6]}
  kSetVel,            // set_vel(qd6): {"q": [6]}
  kWaitForStart,      // wait_for_start()
  kStop,              // stop()
  kTime,              // the match clock (time.time, rospy.get_time, ...)
  kSleep,             // lockstep's time.sleep / rospy.sleep: {"s": seconds >= 0}
  kError,             // the launcher: the script raised, {"text": last line}
};
inline constexpr int kNumOps = 15;

const char* ToString(Op op);

struct Request {
  Op op = Op::kTime;
  std::array<double, 6> q{};  // kSetPos, kCommand, kSetVel; NaN for a null entry
  double seconds = 0.0;       // kSleep
  // Any request may carry --compat 2020's count of ragged arrays made object
  // arrays so far, {"ragged_arrays": N}.
  std::optional<int> ragged_arrays;
  std::string text;  // kHello and kArm: the colour; kError: the message
};

// The longest line a request may be (a request is under 200 bytes).
inline constexpr std::size_t kMaxRequestBytes = 4096;

// Parses one line (without its newline). False with a one-line reason in
// *why for anything that is not a well-formed request.
bool ParseRequest(std::string_view line, Request* request, std::string* why);

}  // namespace lynxstack::team
