#include "lynxstack/team/script_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <thread>
#include <vector>

extern char** environ;

namespace lynxstack::team {
namespace {

// The fd a script reads its channel from (the stand-ins' LYNXSTACK_CHANNEL_FD).
constexpr int kChannelFd = 3;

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

ScriptProcess::~ScriptProcess() {
  Stop(0.0, 0.0);
  if (log_fd_ >= 0) ::close(log_fd_);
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
  log_fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND | O_CLOEXEC, 0644);
  if (log_fd_ < 0) {
    *why = "cannot write the script's log " + path + ": " + std::strerror(errno);
    return false;
  }
  return true;
}

bool ScriptProcess::Start(const ScriptLaunch& launch, LineChannel* channel, std::string* why) {
  if (!OpenLog(launch.log_path, why)) return false;
  int pair[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, pair) != 0) {
    *why = std::string("socketpair: ") + std::strerror(errno);
    return false;
  }
  const int child_channel = HighCloexec(pair[1]);
  const int child_log = ::fcntl(log_fd_, F_DUPFD_CLOEXEC, 10);
  const int devnull = HighCloexec(::open("/dev/null", O_RDONLY | O_CLOEXEC));
  const std::string script_dir = launch.script.substr(0, launch.script.rfind('/') + 1);

  // Everything the child needs, made before fork (the child may only make
  // async-signal-safe calls: the parent can have threads).
  std::vector<std::string> args = {launch.python, "-u", launch.launcher, launch.script,
                                   launch.colour};
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e) {
    const std::string_view v(*e);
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
  const char exec_failed[] = "lynxstack: cannot execute the python interpreter\n";

  const pid_t pid = ::fork();
  if (pid < 0) {
    *why = std::string("fork: ") + std::strerror(errno);
    ::close(pair[0]);
    ::close(child_channel);
    ::close(child_log);
    ::close(devnull);
    return false;
  }
  if (pid == 0) {
    ::setpgid(0, 0);
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    ::dup2(devnull, 0);
    ::dup2(child_log, 1);
    ::dup2(child_log, 2);
    ::dup2(child_channel, kChannelFd);
    ::close_range(kChannelFd + 1, ~0U, 0);
    if (::chdir(script_dir.c_str()) != 0) _exit(126);
    ::execve(argv[0], argv.data(), envp.data());
    [[maybe_unused]] const ssize_t w = ::write(2, exec_failed, sizeof exec_failed - 1);
    _exit(127);
  }
  ::setpgid(pid, pid);  // also here: no race with the first kill(-pid)
  pid_ = pid;
  exit_ = "running";
  ::close(child_channel);
  ::close(child_log);
  ::close(devnull);
  *channel = LineChannel(pair[0]);
  return true;
}

bool ScriptProcess::Exited(double wait_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(wait_s);
  for (;;) {
    siginfo_t info{};
    if (::waitid(P_PID, id_t(pid_), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid != 0) {
      return true;
    }
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

void ScriptProcess::Stop(double grace_s, double term_s) {
  if (pid_ < 0) return;
  if (!Exited(grace_s)) {
    ::kill(-pid_, SIGTERM);
    if (!Exited(term_s)) ::kill(-pid_, SIGKILL);
  }
  // The leader is a zombie or about to be (its pid cannot be reused until it
  // is reaped): whatever it left in its group goes too.
  ::kill(-pid_, SIGKILL);
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  exit_ = WIFEXITED(status) ? "exit " + std::to_string(WEXITSTATUS(status))
                            : "signal " + SignalName(WTERMSIG(status));
  pid_ = -1;
}

void ScriptProcess::Log(const std::string& line) const {
  if (log_fd_ < 0) return;
  const std::string text = line + "\n";
  [[maybe_unused]] const ssize_t w = ::write(log_fd_, text.data(), text.size());
}

}  // namespace lynxstack::team
