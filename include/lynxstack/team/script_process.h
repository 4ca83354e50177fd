#pragma once

// A team script's process: `PYTHON LAUNCHER SCRIPT COLOUR` started in the
// script's folder, in a process group of its own, with one end of a private
// socket pair as its fd 3 (LYNXSTACK_CHANNEL_FD), its stdout and stderr
// through a pipe into a capped log (team/capped_log.h), stdin from
// /dev/null, its address space capped. Only lynxstack holds the other end of
// the socket: nothing listens on any address. Between lynxstack and the
// script stands a supervisor process (team/script_supervisor.h) that ends,
// with the script, every process the script started.

#include <sys/types.h>

#include <cstdint>
#include <memory>
#include <string>

#include "lynxstack/team/channel.h"

namespace lynxstack::team {

struct ScriptLaunch {
  std::string python;    // an absolute path (ResolveExecutable)
  std::string launcher;  // the stand-ins' launcher (standins.h)
  std::string standins_dir;
  std::string script;  // the script's absolute path
  std::string colour;  // "red" or "blue"
  std::string log_path;
  std::string clock;                  // "lockstep" or "realtime", for the stand-ins
  std::string compat;                 // "2020" or empty (LYNXSTACK_COMPAT)
  std::int64_t log_cap_bytes = 0;     // of its output kept in the log; 0: all of it
  std::int64_t memory_cap_bytes = 0;  // RLIMIT_AS of the script and its children; 0: none
  double term_grace_s = 0.5;          // a stop's SIGTERM to SIGKILL
};

class CappedLog;

// `name` if it holds a '/', else its first executable match on PATH; empty if
// there is none.
std::string ResolveExecutable(const std::string& name);

// The interpreter a script runs on when none is named: Debian's
// /usr/bin/python3 (where `apt install python3-numpy` puts numpy, and
// scripts/setup.sh installs it), else the first python3 on PATH. Not
// PATH's first: with pyenv or conda ahead of it, that one has no numpy,
// and every script would fail at `import numpy`. Empty if neither.
std::string DefaultPython();

class ScriptProcess {
 public:
  ScriptProcess();
  ~ScriptProcess();  // kills and reaps a process still running
  ScriptProcess(const ScriptProcess&) = delete;
  ScriptProcess& operator=(const ScriptProcess&) = delete;

  // Starts the script; *channel is lynxstack's end of its socket. False with
  // a reason when the log cannot be opened or the process not made (a
  // python that cannot be executed shows as exit 127 and a line in the log).
  bool Start(const ScriptLaunch& launch, LineChannel* channel, std::string* why);

  // Only the log, for a script lynxstack does not start (external).
  bool OpenLog(const std::string& path, std::string* why);

  // Ends it: waits up to grace_s for it to exit by itself, then SIGTERM to
  // its group, up to the launch's term_grace_s more, then SIGKILL; then every
  // process it left is killed, and the log has all it was given. Idempotent.
  void Stop(double grace_s);

  // "exit N" or "signal SIGNAME" once stopped ("unknown (...)" if its
  // supervisor was killed first); "not started" before.
  const std::string& exit_description() const { return exit_; }
  // Appends one line to the log (lynxstack's own lines, "lynxstack: ...").
  void Log(const std::string& line) const;
  const std::string& log_path() const { return log_path_; }
  // Copies what the log gained since the last call to stderr, each line
  // prefixed (match --verbose).
  void EchoLog(const std::string& prefix);
  // Bytes of the script's output its log's cap dropped (final once stopped).
  std::int64_t log_dropped_bytes() const;

 private:
  bool ScriptEnded(double wait_s);      // the supervisor's report, waited for up to wait_s
  bool SupervisorEnded(double wait_s);  // reaped within wait_s (< 0: however long)
  pid_t supervisor_ = -1;
  double term_grace_s_ = 0.5;
  int status_fd_ = -1;  // the supervisor's report of the script's end
  bool ended_ = false;
  int wait_status_ = 0;
  bool unreported_ = false;  // the supervisor ended without reporting the script's end
  std::unique_ptr<CappedLog> log_;
  int echo_fd_ = -1;  // the log, read from where the last echo stopped
  bool echo_at_line_start_ = true;
  std::string log_path_;
  std::string exit_ = "not started";
};

}  // namespace lynxstack::team
