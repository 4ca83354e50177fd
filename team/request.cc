#include "lynxstack/team/request.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>

namespace lynxstack::team {
namespace {

constexpr Op kOps[kNumOps] = {
    Op::kHello,          Op::kArm,      Op::kGetState,     Op::kGetOpponentState,
    Op::kGetObjectState, Op::kGetPoses, Op::kIsCollided,   Op::kSetPos,
    Op::kCommand,        Op::kSetVel,   Op::kWaitForStart, Op::kStop,
    Op::kTime,           Op::kSleep,    Op::kError};

// The longest error text kept from a script.
constexpr std::size_t kMaxTextBytes = 500;

bool Fail(std::string* why, std::string text) {
  *why = std::move(text);
  return false;
}

bool ParseVector(const nlohmann::json& j, const char* op, std::array<double, 6>* q,
                 std::string* why) {
  const auto it = j.find("q");
  if (it == j.end()) return Fail(why, std::string(op) + ": no \"q\"");
  if (!it->is_array() || it->size() != 6) {
    return Fail(why, std::string(op) + ": \"q\" is not a list of 6 numbers");
  }
  for (std::size_t i = 0; i < 6; ++i) {
    const nlohmann::json& v = (*it)[i];
    if (v.is_null()) {
      (*q)[i] = std::numeric_limits<double>::quiet_NaN();
    } else if (v.is_number()) {
      (*q)[i] = v.get<double>();
    } else {
      return Fail(why, std::string(op) + ": \"q\"[" + std::to_string(i) + "] is not a number");
    }
  }
  return true;
}

bool ParseColour(const nlohmann::json& j, const char* op, std::string* colour, std::string* why) {
  const auto it = j.find("color");
  if (it == j.end() || !it->is_string() ||
      (it->get<std::string>() != "red" && it->get<std::string>() != "blue")) {
    return Fail(why, std::string(op) + ": \"color\" is not \"red\" or \"blue\"");
  }
  *colour = it->get<std::string>();
  return true;
}

}  // namespace

const char* ToString(Op op) {
  switch (op) {
    case Op::kHello:
      return "hello";
    case Op::kArm:
      return "arm";
    case Op::kGetState:
      return "get_state";
    case Op::kGetOpponentState:
      return "get_opponent_state";
    case Op::kGetObjectState:
      return "get_object_state";
    case Op::kGetPoses:
      return "get_poses";
    case Op::kIsCollided:
      return "is_collided";
    case Op::kSetPos:
      return "set_pos";
    case Op::kCommand:
      return "command";
    case Op::kSetVel:
      return "set_vel";
    case Op::kWaitForStart:
      return "wait_for_start";
    case Op::kStop:
      return "stop";
    case Op::kTime:
      return "time";
    case Op::kSleep:
      return "sleep";
    case Op::kError:
      return "error";
  }
  return "unknown";
}

bool ParseRequest(std::string_view line, Request* request, std::string* why) {
  if (line.size() > kMaxRequestBytes) {
    return Fail(why, "a line of " + std::to_string(line.size()) + " bytes (at most " +
                         std::to_string(kMaxRequestBytes) + ")");
  }
  const nlohmann::json j = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return Fail(why, "not JSON");
  if (!j.is_object()) return Fail(why, "not a JSON object");
  const auto op_it = j.find("op");
  if (op_it == j.end() || !op_it->is_string()) return Fail(why, "no \"op\" string");
  const std::string& name = op_it->get_ref<const std::string&>();
  Request r;
  bool known = false;
  for (Op op : kOps) {
    if (name == ToString(op)) {
      r.op = op;
      known = true;
    }
  }
  // The name as JSON (quoted, escaped: a newline in it stays on the line;
  // invalid UTF-8, or a character cut at 40 bytes, replaced).
  if (!known) {
    return Fail(
        why, "unknown op " + nlohmann::json(name.substr(0, 40))
                                 .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
  }
  switch (r.op) {
    case Op::kHello:
    case Op::kArm:
      if (!ParseColour(j, ToString(r.op), &r.text, why)) return false;
      break;
    case Op::kSetPos:
    case Op::kCommand:
    case Op::kSetVel:
      if (!ParseVector(j, ToString(r.op), &r.q, why)) return false;
      break;
    case Op::kSleep: {
      const auto it = j.find("s");
      if (it == j.end() || !it->is_number()) return Fail(why, "sleep: \"s\" is not a number");
      r.seconds = it->get<double>();
      if (!std::isfinite(r.seconds) || r.seconds < 0.0 || r.seconds > 1e6) {
        return Fail(why, "sleep: \"s\" is not in [0, 1e6]");
      }
      break;
    }
    case Op::kError: {
      const auto it = j.find("text");
      if (it == j.end() || !it->is_string()) return Fail(why, "error: \"text\" is not a string");
      r.text = it->get<std::string>().substr(0, kMaxTextBytes);
      break;
    }

    default:
      break;
  }
  if (const auto it = j.find("ragged_arrays"); it != j.end()) {
    if (!it->is_number_integer() || it->get<std::int64_t>() < 0 ||
        it->get<std::int64_t>() > std::numeric_limits<int>::max()) {
      return Fail(why, std::string(ToString(r.op)) + ": \"ragged_arrays\" is not a count");
    }
    r.ragged_arrays = int(it->get<std::int64_t>());
  }
  *request = std::move(r);
  return true;
}

}  // namespace lynxstack::team
