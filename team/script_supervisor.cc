#include "script_supervisor.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>

namespace lynxstack::team {
namespace {

constexpr int kScriptChannelFd = 3;  // the stand-ins' LYNXSTACK_CHANNEL_FD
constexpr int kStatusFd = 0;         // the supervisor's own status pipe, once the script runs
constexpr double kSweepS = 2.0;      // the longest the killing of what the script left may take

void Say(int fd, const char* text) {
  std::size_t n = 0;
  while (text[n] != '\0') ++n;
  [[maybe_unused]] const ssize_t w = ::write(fd, text, n);
}

[[noreturn]] void ExecScript(const SupervisorPlan& p) {
  ::setpgid(0, 0);
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  for (int sig : {SIGPIPE, SIGINT, SIGHUP}) ::signal(sig, SIG_DFL);  // the supervisor's ignored
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // the supervisor gone (killed itself): so is the script
  if (p.memory_cap_bytes > 0) {
    const rlimit cap{p.memory_cap_bytes, p.memory_cap_bytes};
    ::setrlimit(RLIMIT_AS, &cap);
  }
  ::dup2(p.stdin_fd, 0);
  ::dup2(p.output_fd, 1);
  ::dup2(p.output_fd, 2);
  ::dup2(p.channel_fd, kScriptChannelFd);
  ::close_range(kScriptChannelFd + 1, ~0U, 0);
  if (::chdir(p.dir) != 0) {
    Say(2, "lynxstack: cannot enter the script's folder\n");
    _exit(126);
  }
  ::execve(p.argv[0], p.argv, p.envp);
  Say(2, "lynxstack: cannot execute the python interpreter\n");
  _exit(127);
}

// Reaps every child that has ended; the script's end goes to the status pipe.
void ReapAll(pid_t script, bool* script_ended) {
  for (;;) {
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid <= 0) return;
    if (pid == script) {
      const ScriptEnd end{status};
      [[maybe_unused]] const ssize_t w = ::write(kStatusFd, &end, sizeof end);
      *script_ended = true;
    }
  }
}

// Waits for one of `set`'s signals, at most `seconds` (> 0), or without
// end when `forever`; the signal taken, or -1.
int WaitForSignal(const sigset_t& set, double seconds, bool forever) {
  siginfo_t info;
  if (forever) return ::sigwaitinfo(&set, &info);
  const timespec left{time_t(seconds), long((seconds - double(time_t(seconds))) * 1e9)};
  return ::sigtimedwait(&set, &info, &left);
}

double MonotonicS() {
  timespec t;
  ::clock_gettime(CLOCK_MONOTONIC, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// Kills each child listed in /proc/thread-self/children; false if none is
// (the supervisor has one thread, which every re-parented process joins).
bool KillChildren() {
  const int fd = ::open("/proc/thread-self/children", O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  char text[8192];
  bool any = false;
  long pid = 0;
  bool in_number = false;
  for (;;) {
    const ssize_t n = ::read(fd, text, sizeof text);
    if (n <= 0) break;
    for (ssize_t i = 0; i < n; ++i) {
      if (text[i] >= '0' && text[i] <= '9') {
        pid = pid * 10 + (text[i] - '0');
        in_number = true;
      } else if (in_number) {
        ::kill(pid_t(pid), SIGKILL);
        any = true;
        pid = 0;
        in_number = false;
      }
    }
  }
  if (in_number) {
    ::kill(pid_t(pid), SIGKILL);
    any = true;
  }
  ::close(fd);
  return any;
}

}  // namespace

void RunSupervisor(const SupervisorPlan& p) {
  ::setpgid(0, 0);  // a terminal's Ctrl-C is lynxstack's to handle, not ours
  ::prctl(PR_SET_CHILD_SUBREAPER, 1);
  ::prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (::getppid() != p.parent) _exit(0);  // lynxstack ended before the prctl
  for (int sig : {SIGCHLD, SIGTERM}) ::signal(sig, SIG_DFL);
  for (int sig : {SIGPIPE, SIGINT, SIGHUP}) ::signal(sig, SIG_IGN);
  sigset_t waited;
  sigemptyset(&waited);
  sigaddset(&waited, SIGCHLD);
  sigaddset(&waited, SIGTERM);
  ::sigprocmask(SIG_SETMASK, &waited, nullptr);  // taken by sigwaitinfo, never delivered

  const pid_t script = ::_Fork();  // no atfork handlers: they are not async-signal-safe
  if (script == 0) ExecScript(p);
  if (script > 0) ::setpgid(script, script);  // as the child does: a stop at once finds its group
  // Only the status pipe stays open here: the script's output and channel
  // must close when it and its children do.
  ::dup2(p.status_fd, kStatusFd);
  ::close_range(kStatusFd + 1, ~0U, 0);
  if (script < 0) _exit(125);

  bool ended = false;
  for (bool term = false; !term;) {
    term = WaitForSignal(waited, 0.0, /*forever=*/true) == SIGTERM;
    ReapAll(script, &ended);
  }
  // Stopped: the script first, gently, then everything it left.
  if (!ended) {
    ::kill(-script, SIGTERM);
    sigset_t children;
    sigemptyset(&children);
    sigaddset(&children, SIGCHLD);
    const double until = MonotonicS() + p.term_grace_s;
    for (double left = p.term_grace_s; !ended && left > 0.0; left = until - MonotonicS()) {
      WaitForSignal(children, left, /*forever=*/false);
      ReapAll(script, &ended);
    }
  }
  // Each round kills every child left (those the dead re-parent to us come
  // in the next); bounded, should a child not die (uninterruptible sleep)
  // or /proc not list children.
  const double sweep_until = MonotonicS() + kSweepS;
  while (MonotonicS() < sweep_until) {
    // Its group only while the script is unreaped: once reaped, its pid
    // may name another process's group.
    if (!ended) ::kill(-script, SIGKILL);
    const bool any = KillChildren();
    ReapAll(script, &ended);
    siginfo_t info{};
    if (!any && ::waitid(P_ALL, 0, &info, WEXITED | WNOHANG | WNOWAIT) < 0 && errno == ECHILD) {
      break;  // no child left, not even one still to be reaped
    }
    const timespec ms{0, 1000000};
    ::nanosleep(&ms, nullptr);
  }
  _exit(0);
}

}  // namespace lynxstack::team
