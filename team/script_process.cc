#include "lynxstack/team/script_process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <thread>
#include <vector>

#include "capped_log.h"
#include "script_supervisor.h"

extern char** environ;

namespace lynxstack::team {
namespace {

// The fd a script reads its channel from (the stand-ins' LYNXSTACK_CHANNEL_FD).
constexpr int kChannelFd = 3;
// How long the log's drain may take, once every process of the script is gone.
constexpr double kLogFinishS = 2.0;
// Beyond the script's SIGTERM grace, how long the supervisor may take to end
// (its sweep of what the script left takes up to 2 s).
constexpr double kSupervisorSlackS = 3.0;

// An fd at or above 10 with close-on-exec, so that the child's dup2 onto
// 0..3 can never clobber one of the others.
int HighCloexec(int fd) {
  const int high = ::fcntl(fd, F_DUPFD_CLOEXEC, 10);
  ::close(fd);
  return high;
}

std::string SignalName(int sig) {
  const char* abbrev = ::sigabbrev_np(sig);
  return abbrev ? std::string("SIG") + abbrev : std::to_string(sig);
}

}  // namespace

std::string ResolveExecutable(const std::string& name) {
  if (name.empty()) return "";
  if (name.find('/') != std::string::npos) return ::access(name.c_str(), X_OK) == 0 ? name : "";
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    std::size_t end = dirs.find(':', start);
    if (end == std::string::npos) end = dirs.size();
    const std::string dir = end > start ? dirs.substr(start, end - start) : ".";
    const std::string candidate = dir + "/" + name;
    struct stat st;
    if (::stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) &&
        ::access(candidate.c_str(), X_OK) == 0) {
      return candidate;
    }
    start = end + 1;
  }
  return "";
}

std::string DefaultPython() {
  if (::access("/usr/bin/python3", X_OK) == 0) return "/usr/bin/python3";
  return ResolveExecutable("python3");
}

ScriptProcess::ScriptProcess() = default;

ScriptProcess::~ScriptProcess() {
  Stop(0.0);
  if (echo_fd_ >= 0) ::close(echo_fd_);
}

void ScriptProcess::EchoLog(const std::string& prefix) {
  if (echo_fd_ < 0 && !log_path_.empty())
    echo_fd_ = ::open(log_path_.c_str(), O_RDONLY | O_CLOEXEC);
  if (echo_fd_ < 0) return;
  char chunk[4096];
  ssize_t n;
  while ((n = ::read(echo_fd_, chunk, sizeof chunk)) > 0) {
    std::string out;
    for (ssize_t i = 0; i < n; ++i) {
      if (echo_at_line_start_) out += prefix;
      out += chunk[i];
      echo_at_line_start_ = chunk[i] == '\n';
    }
    [[maybe_unused]] const ssize_t w = ::write(2, out.data(), out.size());
  }
}

bool ScriptProcess::OpenLog(const std::string& path, std::string* why) {
  log_path_ = path;
  log_ = std::make_unique<CappedLog>();
  return log_->Open(path, why);
}

std::int64_t ScriptProcess::log_dropped_bytes() const { return log_ ? log_->dropped_bytes() : 0; }

bool ScriptProcess::Start(const ScriptLaunch& launch, LineChannel* channel, std::string* why) {
  if (!OpenLog(launch.log_path, why)) return false;
  int pair[2], output[2], status[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, pair) != 0) {
    *why = std::string("socketpair: ") + std::strerror(errno);
    return false;
  }
  if (::pipe2(output, O_CLOEXEC) != 0) {
    *why = std::string("pipe: ") + std::strerror(errno);
    for (int fd : pair) ::close(fd);
    return false;
  }
  if (::pipe2(status, O_CLOEXEC) != 0) {
    *why = std::string("pipe: ") + std::strerror(errno);
    for (int fd : {pair[0], pair[1], output[0], output[1]}) ::close(fd);
    return false;
  }
  // High fds with close-on-exec: the script's dup2 onto 0..3 cannot clobber one.
  const int child_channel = HighCloexec(pair[1]);
  const int child_output = HighCloexec(output[1]);
  const int child_status = HighCloexec(status[1]);
  const int devnull = HighCloexec(::open("/dev/null", O_RDONLY | O_CLOEXEC));
  const auto close_all = [&] {
    for (int fd :
         {child_channel, child_output, child_status, devnull, pair[0], output[0], status[0]}) {
      if (fd >= 0) ::close(fd);
    }
  };
  if (child_channel < 0 || child_output < 0 || child_status < 0 || devnull < 0) {
    *why = std::string("cannot make the script's file descriptors: ") + std::strerror(errno);
    close_all();
    return false;
  }
  const std::string script_dir = launch.script.substr(0, launch.script.rfind('/') + 1);

  // Everything the child needs, made before fork (the child may only make
  // async-signal-safe calls: the parent can have threads).
  std::vector<std::string> args = {launch.python, "-u", launch.launcher, launch.script,
                                   launch.colour};
  std::vector<std::string> env;
  bool asan_preloaded = false;
  for (char** e = environ; *e; ++e) {
    const std::string_view v(*e);
    asan_preloaded |= v.rfind("LD_PRELOAD=", 0) == 0 && v.find("libasan") != std::string::npos;
    if (v.rfind("LYNXSTACK_CHANNEL_FD=", 0) == 0 || v.rfind("PYTHONHASHSEED=", 0) == 0 ||
        v.rfind("LYNXSTACK_COMPAT=", 0) == 0) {
      continue;
    }
    env.emplace_back(v);
  }
  env.push_back("LYNXSTACK_CHANNEL_FD=" + std::to_string(kChannelFd));
  env.push_back("LYNXSTACK_STANDINS=" + launch.standins_dir);
  env.push_back("LYNXSTACK_CLOCK=" + launch.clock);
  if (!launch.compat.empty()) env.push_back("LYNXSTACK_COMPAT=" + launch.compat);
  env.push_back("PYTHONHASHSEED=0");  // the same script, the same set order
  env.push_back("PYTHONDONTWRITEBYTECODE=1");
  std::vector<char*> argv, envp;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  for (std::string& e : env) envp.push_back(e.data());
  envp.push_back(nullptr);
  SupervisorPlan plan;
  plan.argv = argv.data();
  plan.envp = envp.data();
  plan.dir = script_dir.c_str();
  plan.stdin_fd = devnull;
  plan.output_fd = child_output;
  plan.channel_fd = child_channel;
  plan.status_fd = child_status;
  // AddressSanitizer preloaded into the script's python (the sanitized
  // Python tests) reserves terabytes of address space for its shadow: no
  // address-space cap can apply there.
  plan.memory_cap_bytes =
      asan_preloaded ? 0 : rlim_t(std::max<std::int64_t>(launch.memory_cap_bytes, 0));
  if (asan_preloaded && launch.memory_cap_bytes > 0) {
    Log("lynxstack: AddressSanitizer is preloaded (LD_PRELOAD): the script's memory cap is not "
        "applied (its shadow memory needs terabytes of address space)");
  }
  plan.term_grace_s = launch.term_grace_s;
  plan.parent = ::getpid();

  // No signal handler of lynxstack's may run in the child before the
  // supervisor has set its own dispositions.
  sigset_t all, before;
  sigfillset(&all);
  ::pthread_sigmask(SIG_SETMASK, &all, &before);
  const pid_t pid = ::fork();
  if (pid == 0) RunSupervisor(plan);
  const int fork_errno = errno;
  ::pthread_sigmask(SIG_SETMASK, &before, nullptr);
  for (int fd : {child_channel, child_output, child_status, devnull}) ::close(fd);
  if (pid < 0) {
    *why = std::string("fork: ") + std::strerror(fork_errno);
    for (int fd : {pair[0], output[0], status[0]}) ::close(fd);
    return false;
  }
  supervisor_ = pid;
  term_grace_s_ = launch.term_grace_s;
  status_fd_ = status[0];
  exit_ = "running";
  log_->Drain(output[0], launch.log_cap_bytes);
  *channel = LineChannel(pair[0]);
  channel->WatchEnd(status_fd_);  // a process the script left may hold its end open
  return true;
}

bool ScriptProcess::SupervisorEnded(double wait_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(wait_s);
  for (;;) {
    int status = 0;
    const pid_t r = ::waitpid(supervisor_, &status, wait_s < 0 ? 0 : WNOHANG);
    if (r == supervisor_ || (r < 0 && errno != EINTR)) return true;
    if (wait_s >= 0 && std::chrono::steady_clock::now() >= deadline) return false;
    if (r == 0) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

bool ScriptProcess::ScriptEnded(double wait_s) {
  if (ended_) return true;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(wait_s);
  for (;;) {
    const auto left = deadline - std::chrono::steady_clock::now();
    pollfd p{status_fd_, POLLIN, 0};
    const int ms =
        int(std::max<std::int64_t>(0, std::chrono::ceil<std::chrono::milliseconds>(left).count()));
    if (::poll(&p, 1, ms) > 0) {
      ScriptEnd end;
      const ssize_t n = ::read(status_fd_, &end, sizeof end);
      if (n < 0 && errno == EINTR) continue;
      ended_ = true;
      if (n == ssize_t(sizeof end)) {
        wait_status_ = end.wait_status;
      } else {  // the supervisor ended without a word: killed
        unreported_ = true;
      }
      return true;
    }
    if (std::chrono::steady_clock::now() >= deadline) return false;
  }
}

void ScriptProcess::Stop(double grace_s) {
  if (supervisor_ < 0) return;
  ScriptEnded(grace_s);
  ::kill(supervisor_, SIGTERM);  // ends the script if it runs, and all it left
  if (!SupervisorEnded(term_grace_s_ + kSupervisorSlackS)) {
    // Stopped (SIGSTOP from the script, which runs as we do) or stuck: it
    // goes (SIGKILL ends a stopped process too), and what it did not kill
    // may remain.
    ::kill(supervisor_, SIGKILL);
    SupervisorEnded(-1.0);
    char text[160];
    std::snprintf(text, sizeof text,
                  "lynxstack: the script's supervisor did not end within %.1f s of its stop: "
                  "killed; processes the script started may remain",
                  term_grace_s_ + kSupervisorSlackS);
    Log(text);
  }
  supervisor_ = -1;
  ScriptEnded(0.0);  // what it reported before it ended, or nothing: killed
  ::close(status_fd_);
  status_fd_ = -1;
  log_->Finish(kLogFinishS);
  exit_ = unreported_               ? "unknown (its supervisor was killed)"
          : WIFEXITED(wait_status_) ? "exit " + std::to_string(WEXITSTATUS(wait_status_))
                                    : "signal " + SignalName(WTERMSIG(wait_status_));
}

void ScriptProcess::Log(const std::string& line) const {
  if (log_) log_->WriteLine(line);
}

}  // namespace lynxstack::team
