#include "lynxstack/team/script_policy.h"

#include <poll.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <thread>

#include "lynxstack/team/reply.h"

namespace lynxstack::team {
namespace {

using Json = ReplyJson;

// Malformed requests logged one by one; beyond, only counted.
constexpr int kMaxMalformedLogged = 20;
// The ends of a match: a script that ended by itself or sees its channel
// close is waited for this long, then has this long after SIGTERM.
constexpr double kExitGraceS = 2.0, kTermGraceS = 0.5;

WallClock::time_point After(WallClock::time_point t, double s) {
  return t + std::chrono::duration_cast<WallClock::duration>(std::chrono::duration<double>(s));
}

const char* Colour(Team t) { return t == Team::kRed ? "red" : "blue"; }

std::string TimeText(double t_s) {
  char text[32];
  std::snprintf(text, sizeof text, "t = %.2f s", t_s);
  return text;
}

double ReplyTimeOf(const std::optional<Observation>& tick) { return tick ? tick->t_s : 0.0; }

}  // namespace

ScriptPolicy::ScriptPolicy(Team team, const ScriptConfig& config)
    : team_(team), config_(config), setpoints_(LynxModel::Al5d(), kControlPeriodS) {
  report_.path = config.path;
  report_.log_path = config.log_path;
  std::string why;
  ScriptLaunch launch;
  launch.python = config.python.empty() ? DefaultPython() : ResolveExecutable(config.python);
  launch.script = config.path;
  launch.colour = Colour(team);
  launch.log_path = config.log_path;
  launch.clock = ToString(config.clock);
  launch.compat = config.compat;
  launch.log_cap_bytes = std::int64_t(config.log_mb * 1e6);
  launch.memory_cap_bytes = std::int64_t(config.memory_mb * 1e6);
  launch.term_grace_s = kTermGraceS;
  report_.compat = config.compat;
  if (!config.external && launch.python.empty()) {
    report_.failure = config.python.empty()
                          ? "no /usr/bin/python3 and no python3 on PATH (--python)"
                          : "no python interpreter '" + config.python + "' (--python)";
  } else if (!standins_.Create(&why)) {
    report_.failure = why;
  } else if (config.external) {
    if (process_.OpenLog(config.log_path, &why) &&
        listener_.Listen(standins_.path() + "/channel.sock", &why)) {
      alive_ = true;
      std::fprintf(stderr,
                   "lynxstack: %s waits %.0f s for a script started by hand, in its folder:\n"
                   "  LYNXSTACK_SOCKET=%s LYNXSTACK_CLOCK=%s%s PYTHONHASHSEED=0 %s %s "
                   "final.py %s\n",
                   Colour(team), config.connect_timeout_s, listener_.path().c_str(),
                   launch.clock.c_str(),
                   config.compat.empty() ? "" : (" LYNXSTACK_COMPAT=" + config.compat).c_str(),
                   launch.python.empty() ? "python3" : launch.python.c_str(),
                   standins_.launcher().c_str(), Colour(team));
    } else {
      report_.failure = why;
    }
  } else {
    launch.standins_dir = standins_.path();
    launch.launcher = standins_.launcher();
    if (process_.Start(launch, &channel_, &why)) {
      alive_ = true;
    } else {
      report_.failure = why;
    }
  }
  if (!report_.failure.empty()) process_.Log("lynxstack: " + report_.failure);
  launched_wall_ = WallClock::now();
}

bool ScriptPolicy::Connected(WallClock::time_point deadline) {
  if (channel_.open()) return true;
  if (listener_.listening() && listener_.Accept(deadline, &channel_)) return true;
  if (WallClock::now() >= After(launched_wall_, config_.connect_timeout_s)) {
    char text[120];
    std::snprintf(text, sizeof text, "no script connected within %.1f s of wall time",
                  config_.connect_timeout_s);
    Fail(text);
  }
  return false;
}

ScriptPolicy::~ScriptPolicy() { EndMatch(); }

void ScriptPolicy::Fail(const std::string& failure) {
  if (report_.failure.empty()) report_.failure = failure;
  process_.Log("lynxstack: " + failure + "; its arm holds its set-point from here on");
  alive_ = false;
  channel_.Close();
  setpoints_.Hold();
  deferred_.reset();
  // Stopped now, not at the end: a hung script would spin beside the match.
  if (process_.exit_description() == "running") {
    process_.Stop(0.0);
    Stopped();
  }
}

void ScriptPolicy::Stopped() {
  report_.exit = process_.exit_description();
  report_.log_dropped_bytes = process_.log_dropped_bytes();
  if (config_.memory_mb > 0.0 && report_.error.find("MemoryError") != std::string::npos &&
      report_.failure.empty()) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "it ran out of memory under its cap of %.0f MB of address space "
                  "(--script-memory-mb)",
                  config_.memory_mb);
    report_.failure = text;
    process_.Log("lynxstack: " + report_.failure);
  }
}

double ScriptPolicy::ReplyTime() const {
  if (!tick_) return 0.0;
  if (config_.clock == Clock::kLockstep) return tick_->t_s;
  // Realtime: the tick's time and the wall time since, within the period.
  const double since = std::chrono::duration<double>(WallClock::now() - tick_wall_).count();
  return tick_->t_s + std::clamp(since, 0.0, kControlPeriodS * 0.999);
}

void ScriptPolicy::Reply(const std::string& json_line) {
  if (!channel_.Write(json_line + "\n", After(WallClock::now(), config_.reply_timeout_s))) {
    Fail("the script stopped reading its replies (" + TimeText(ReplyTimeOf(tick_)) + ")");
  }
}

void ScriptPolicy::BeginTick(const Observation& o) {
  tick_ = o;
  ++tick_index_;
  tick_wall_ = WallClock::now();
  objects_.Update(o.blocks);
  requests_this_tick_ = 0;
  answered_kinds_ = 0;
  clock_reads_in_a_row_ = 0;
}

bool ScriptPolicy::ready() const {
  return !alive_ || waiting_for_start_ || report_.commands > 0 ||
         WallClock::now() >= After(launched_wall_, config_.connect_timeout_s);
}

JointCommand ScriptPolicy::Step(const Observation& o) {
  BeginTick(o);
  if (alive_) {
    if (config_.clock == Clock::kLockstep) {
      RunUntilWaiting();
    } else {
      if (deferred_ && deferred_->due_tick <= tick_index_) {
        const Request r = deferred_->request;
        deferred_.reset();
        Answer(r);
      }
      ServeReadable();
    }
  }
  if (config_.echo) process_.EchoLog(std::string("[") + Colour(team_) + "] ");
  JointCommand c = setpoints_.Next();
  if (poison_) {  // the command guard holds this one and counts it
    c.q_ref.setConstant(std::numeric_limits<double>::quiet_NaN());
    poison_ = false;
  }
  return c;
}

void ScriptPolicy::RunUntilWaiting() {
  if (deferred_) {
    if (deferred_->due_tick > tick_index_) return;
    const Request r = deferred_->request;
    deferred_.reset();
    Admit(r);  // a new tick: admitted, and counted as this tick's
    Answer(r);
  }
  while (alive_ && requests_this_tick_ < kMaxRequestsPerTick && !deferred_) {
    const auto deadline = hello_ ? After(WallClock::now(), config_.reply_timeout_s)
                                 : After(launched_wall_, config_.connect_timeout_s);
    if (!Connected(deadline) || !HandleNextLine(deadline)) return;
  }
}

void ScriptPolicy::ServeReadable() {
  if (alive_ && !Connected(WallClock::now())) return;
  while (wants_requests() && channel_.Readable()) {
    if (!HandleNextLine(WallClock::now())) return;
  }
  if (alive_ && !hello_ && WallClock::now() >= After(launched_wall_, config_.connect_timeout_s)) {
    char text[120];
    std::snprintf(text, sizeof text, "the script did not connect within %.1f s of wall time",
                  config_.connect_timeout_s);
    Fail(text);
  }
}

bool ScriptPolicy::HandleNextLine(WallClock::time_point deadline) {
  std::string line;
  const LineChannel::Status status = channel_.ReadLine(deadline, kMaxRequestBytes, &line);
  const double t = ReplyTimeOf(tick_);
  switch (status) {
    case LineChannel::Status::kTimeout: {
      if (config_.clock == Clock::kRealtime && hello_) return false;  // just idle
      char text[160];
      std::snprintf(text, sizeof text,
                    hello_ ? "no request within %.1f s of wall time at %s: hung, stopped"
                           : "the script did not connect within %.1f s of wall time%s",
                    hello_ ? config_.reply_timeout_s : config_.connect_timeout_s,
                    hello_ ? TimeText(t).c_str() : "");
      Fail(text);
      return false;
    }
    case LineChannel::Status::kClosed:
      if (!hello_) {
        Fail("the script ended before it connected");
      } else {  // not a failure: a script may end when it is done
        report_.ended_s = t;
        process_.Log("lynxstack: the script ended (or closed its channel) at " + TimeText(t) +
                     "; its arm holds its set-point from here on");
        alive_ = false;
        channel_.Close();
        setpoints_.Hold();
        deferred_.reset();
      }
      return false;
    case LineChannel::Status::kTooLong:
    case LineChannel::Status::kLine:
      break;
  }
  ++requests_this_tick_;
  Request r;
  std::string why = "a line longer than " + std::to_string(kMaxRequestBytes) + " bytes";
  if (status == LineChannel::Status::kTooLong || !ParseRequest(line, &r, &why)) {
    ++report_.malformed;
    if (report_.malformed <= kMaxMalformedLogged) {
      process_.Log(
          "lynxstack: " + TimeText(t) + ": malformed request (" + why + "): " + line.substr(0, 80) +
          (report_.malformed == kMaxMalformedLogged ? " (further ones only counted)" : ""));
    }
    Reply(Json{{"ok", false}, {"t", t}, {"error", "malformed request: " + why}}.dump());
    clock_reads_in_a_row_ = 0;
    return true;
  }
  if (r.ragged_arrays) report_.ragged_arrays = std::max(report_.ragged_arrays, *r.ragged_arrays);
  if (!Admit(r)) {
    deferred_ = Deferred{r, tick_index_ + 1};
    return false;
  }
  if (r.op == Op::kSleep && hello_) {
    // Wakes at the first tick at or after t + s, and never this one.
    const double wake_tick = std::ceil((t + r.seconds) / kControlPeriodS - 1e-9);
    deferred_ = Deferred{r, std::max(tick_index_ + 1, std::int64_t(wake_tick))};
    return false;
  }
  if (r.op == Op::kWaitForStart && !tick_) {  // realtime, before the start
    waiting_for_start_ = true;
    deferred_ = Deferred{r, 0};
    return false;
  }
  Answer(r);
  return true;
}

bool ScriptPolicy::Admit(const Request& r) {
  if (config_.clock == Clock::kRealtime || !tick_ || r.op == Op::kSleep) return true;
  const unsigned bit = 1u << unsigned(r.op);
  const bool is_time = r.op == Op::kTime;
  const bool wait =
      is_time ? clock_reads_in_a_row_ >= kMaxClockReadsInARow : (answered_kinds_ & bit) != 0;
  if (wait) return false;
  answered_kinds_ |= bit;
  clock_reads_in_a_row_ = is_time ? clock_reads_in_a_row_ + 1 : 0;
  return true;
}

void ScriptPolicy::Answer(const Request& r) {
  const double t = ReplyTime();
  Json reply = OkReply(t);
  const auto refuse = [&](const std::string& error) {
    process_.Log("lynxstack: " + TimeText(t) + ": " + std::string(ToString(r.op)) +
                 " refused: " + error);
    Reply(RefusalReply(t, error).dump());
  };
  const bool arm_op = r.op != Op::kHello && r.op != Op::kArm && r.op != Op::kTime &&
                      r.op != Op::kSleep && r.op != Op::kError;
  if (r.op != Op::kHello && !hello_) return refuse("the launcher's hello must come first");
  if (arm_op && !arm_) return refuse("no ArmController yet");
  switch (r.op) {
    case Op::kHello:
      if (hello_) return refuse("hello twice");
      if (r.text != Colour(team_)) return refuse("this script plays " + std::string(Colour(team_)));
      hello_ = true;
      reply["clock"] = ToString(config_.clock);
      reply["period_s"] = kControlPeriodS;
      break;
    case Op::kArm:
      if (arm_) {
        return refuse("an ArmController for " + std::string(Colour(team_)) +
                      " exists already: one a script");
      }
      if (r.text != Colour(team_)) {
        return refuse("this script plays " + std::string(Colour(team_)) + ", not " + r.text);
      }
      arm_ = true;
      break;
    case Op::kGetState:
    case Op::kGetOpponentState: {
      std::optional<std::pair<CourseVector, CourseVector>> state;
      if (tick_) state = CourseRounded(r.op == Op::kGetState ? tick_->own : tick_->opponent);
      AddArmState(state ? &*state : nullptr, &reply);
      break;
    }
    case Op::kGetObjectState:
      AddObjectState(objects_.State(), &reply);
      break;
    case Op::kGetPoses:
      AddFramePoses(team_, tick_ ? &tick_->own.q : nullptr, &reply);
      break;
    case Op::kIsCollided:
      reply["collided"] = tick_ && tick_->collided;
      break;
    case Op::kSetPos:
    case Op::kCommand:
    case Op::kSetVel: {
      ++report_.commands;
      if (stopped_) return refuse("stop() was called");
      int bad = -1;
      for (int i = 5; i >= 0; --i) {
        if (!std::isfinite(r.q[std::size_t(i)])) bad = i;
      }
      if (bad >= 0) {
        const std::string warning = std::string(ToString(r.op)) + ": entry " +
                                    std::to_string(bad + 1) +
                                    " is not finite; the command guard holds the arm";
        process_.Log("lynxstack: " + TimeText(t) + ": " + warning);
        reply["warnings"] = {warning};
        setpoints_.Hold();
        poison_ = true;
        break;
      }
      if (r.op == Op::kCommand) setpoints_.Command(r.q);
      if (r.op == Op::kSetVel) setpoints_.SetVel(r.q);
      if (r.op == Op::kSetPos) {
        // Before the start (realtime) the arm is where every arm starts.
        reply["warnings"] = setpoints_.SetPos(r.q, tick_ ? tick_->own : ArmState{});
      }
      break;
    }
    case Op::kWaitForStart:
      waiting_for_start_ = false;
      break;
    case Op::kStop:
      stopped_ = true;
      setpoints_.Hold();
      break;
    case Op::kTime:
    case Op::kSleep:
      break;
    case Op::kError:
      report_.error = r.text;
      break;
  }
  Reply(reply.dump());
}

void ScriptPolicy::EndMatch() {
  channel_.Close();  // the script's next request ends it (MatchOver, exit 0)
  alive_ = false;
  if (config_.external) report_.exit = "external";
  if (process_.exit_description() == "running") {
    process_.Stop(kExitGraceS);
    Stopped();
  }
  if (config_.echo) process_.EchoLog(std::string("[") + Colour(team_) + "] ");
}

void ServeScriptsUntil(const std::vector<ScriptPolicy*>& scripts, WallClock::time_point deadline) {
  for (;;) {
    std::vector<pollfd> fds;
    std::vector<ScriptPolicy*> owners;
    for (ScriptPolicy* s : scripts) {
      if (!s->alive()) continue;
      s->ServeReadable();
      if (s->wants_requests()) {
        fds.push_back({s->fd(), POLLIN, 0});
        owners.push_back(s);
      }
    }
    const auto left = deadline - WallClock::now();
    if (left <= WallClock::duration::zero()) return;
    const int ms = int(std::chrono::ceil<std::chrono::milliseconds>(left).count());
    if (fds.empty()) {
      std::this_thread::sleep_for(left);
      return;
    }
    ::poll(fds.data(), fds.size(), std::min(ms, 100));
  }
}

}  // namespace lynxstack::team
