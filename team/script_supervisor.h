#pragma once

// The process between lynxstack and a team script: forked by ScriptProcess,
// it starts the script and ends it, and with it every process the script
// started, a detached one (setsid, a double fork) included.
//
// It is Linux's child subreaper (PR_SET_CHILD_SUBREAPER): a process the
// script leaves behind is re-parented to it, not to init, so its children
// (/proc/thread-self/children) are exactly what remains of the script. It
// has no other children. Everything here runs in a child forked from a
// process that may have threads: system calls only, nothing that allocates
// or locks.

#include <sys/resource.h>
#include <sys/types.h>

namespace lynxstack::team {

// What the supervisor needs, all made before the fork.
struct SupervisorPlan {
  char* const* argv = nullptr;  // the script's command: argv[0] an absolute path
  char* const* envp = nullptr;
  const char* dir = nullptr;                           // its working directory
  int stdin_fd = -1, output_fd = -1, channel_fd = -1;  // become its 0, 1 and 2, and 3
  int status_fd = -1;           // where the script's end is written (ScriptEnd), once
  rlim_t memory_cap_bytes = 0;  // RLIMIT_AS of the script and its children; 0: none
  double term_grace_s = 0.5;    // from SIGTERM to SIGKILL, when stopped
  pid_t parent = 0;             // lynxstack: if it is gone, so is the supervisor
};

// Written to status_fd when the script itself has ended.
struct ScriptEnd {
  int wait_status = 0;  // as waitpid gives it
};

// Starts the script, reports its end, and on SIGTERM (lynxstack's stop, or
// lynxstack's own death: PR_SET_PDEATHSIG) ends it: SIGTERM to its process
// group, term_grace_s, SIGKILL; then kills every process left until none is.
// Never returns.
[[noreturn]] void RunSupervisor(const SupervisorPlan& plan);

}  // namespace lynxstack::team
