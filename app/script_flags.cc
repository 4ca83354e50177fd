#include "script_flags.h"

#include <CLI/CLI.hpp>

namespace lynxstack::app {
void AddScriptFlags(CLI::App* cmd, api::ScriptSettings* flags, const std::string& default_clock) {
  flags->clock = default_clock;
  cmd->add_option("--clock", flags->clock,
                  "a script team's clock: lockstep (match time advances while every script "
                  "waits: repeatable, faster than real time) or realtime (the wall clock's pace, "
                  "as Gazebo)")
      ->check(CLI::IsMember({"lockstep", "realtime"}))
      ->capture_default_str();
  cmd->add_option("--python", flags->python,
                  "the interpreter that runs a script (it must have numpy); by default "
                  "Debian's /usr/bin/python3, else the first python3 on PATH");
  cmd->add_option("--compat", flags->compat,
                  "2020: read a script team's own modules as Python 2.7 and run numpy as 1.13 "
                  "did, as the course's 2020 code ran (docs/TEAM_SCRIPTS.md)")
      ->check(CLI::IsMember({"2020"}));
  cmd->add_option("--script-log-mb", flags->log_mb,
                  "of a script's output, at most this many MB are kept in its log (the rest is "
                  "dropped and counted); 0: no cap")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  cmd->add_option("--script-memory-mb", flags->memory_mb,
                  "a script's address space (with every process it starts), at most, in MB: "
                  "beyond it its allocations fail (MemoryError); 0: no cap")
      ->check(CLI::Range(0.0, 1e7))
      ->capture_default_str();
  cmd->add_option("--script-timeout", flags->timeout_s,
                  "wall time (s) lynxstack waits on a script's next request before it stops it as "
                  "hung (lockstep)")
      ->check(CLI::Range(0.05, 600.0))
      ->capture_default_str();
}

}  // namespace lynxstack::app
