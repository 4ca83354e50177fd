#include "lynxstack/trials/worker_pool.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <exception>
#include <stdexcept>

#include "lynxstack/core/stop_request.h"

namespace lynxstack::trials {
namespace {

using Clock = std::chrono::steady_clock;

struct Worker {
  int task = 0;
  pid_t pid = -1;
  int fd = -1;  // read end of the worker's pipe
  std::string data;
  Clock::time_point start;
  bool killed = false;
};

// The first byte of a worker's message: its task returned, or threw.
constexpr char kReturned = 'R', kThrew = 'E';

void WriteAll(int fd, const std::string& s) {
  std::size_t off = 0;
  while (off < s.size()) {
    const ssize_t n = ::write(fd, s.data() + off, s.size() - off);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    off += std::size_t(n);
  }
}

Worker Start(int task, const std::function<std::string(int)>& fn) {
  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  std::fflush(nullptr);  // nothing buffered is written twice
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    ::close(fds[0]);
    std::string message;
    try {
      message = kReturned + fn(task);
    } catch (const std::exception& e) {
      message = kThrew + std::string(e.what());
    } catch (...) {
      message = kThrew + std::string("an exception that is not a std::exception");
    }
    WriteAll(fds[1], message);
    ::close(fds[1]);
    std::fflush(nullptr);
    ::_exit(0);  // no atexit handlers, no static destructors of the parent's state
  }
  ::close(fds[1]);
  ::fcntl(fds[0], F_SETFL, ::fcntl(fds[0], F_GETFL) | O_NONBLOCK);
  Worker w;
  w.task = task;
  w.pid = pid;
  w.fd = fds[0];
  w.start = Clock::now();
  return w;
}

// Reads what is there; true at end of file.
bool Drain(Worker& w) {
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(w.fd, buf, sizeof buf);
    if (n > 0) {
      w.data.append(buf, std::size_t(n));
      continue;
    }
    if (n == 0) return true;
    if (errno == EINTR) continue;
    return errno != EAGAIN && errno != EWOULDBLOCK;
  }
}

WorkerOutcome Reap(Worker& w) {
  ::close(w.fd);
  int status = 0;
  while (::waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
  }
  WorkerOutcome o;
  o.wall_time_s = std::chrono::duration<double>(Clock::now() - w.start).count();
  if (w.killed) {
    o.status = WorkerOutcome::Status::kTimeout;
    o.detail = "killed at the time limit";
  } else if (WIFSIGNALED(status)) {
    o.status = WorkerOutcome::Status::kCrashed;
    const int sig = WTERMSIG(status);
    o.detail = "signal " + std::to_string(sig) + " (" + ::strsignal(sig) + ")";
  } else if (WIFEXITED(status) && WEXITSTATUS(status) != 0) {
    o.status = WorkerOutcome::Status::kFailed;
    o.detail = "the worker exited with status " + std::to_string(WEXITSTATUS(status));
  } else if (w.data.empty()) {
    o.status = WorkerOutcome::Status::kFailed;
    o.detail = "the worker exited without a result";
  } else if (w.data[0] == kThrew) {
    o.status = WorkerOutcome::Status::kFailed;
    o.detail = w.data.substr(1);
  } else {
    o.output = w.data.substr(1);
  }
  return o;
}

}  // namespace

void RunInWorkers(const std::vector<int>& tasks, int jobs, double time_limit_s,
                  const std::function<std::string(int)>& task,
                  const std::function<void(int, const WorkerOutcome&)>& done) {
  if (jobs < 1) throw std::invalid_argument("RunInWorkers: jobs must be at least 1");
  std::vector<Worker> running;
  std::size_t next = 0;
  while (next < tasks.size() || !running.empty()) {
    if (StopRequested()) {  // no worker is left behind
      for (Worker& w : running) ::kill(w.pid, SIGKILL);
      for (Worker& w : running) Reap(w);
      throw Stopped();
    }
    while (next < tasks.size() && int(running.size()) < jobs) {
      running.push_back(Start(tasks[next++], task));
    }
    std::vector<pollfd> fds;
    for (const Worker& w : running) fds.push_back({w.fd, POLLIN, 0});
    ::poll(fds.data(), nfds_t(fds.size()), 100);
    for (std::size_t i = 0; i < running.size();) {
      Worker& w = running[i];
      bool finished = Drain(w);
      const double age = std::chrono::duration<double>(Clock::now() - w.start).count();
      if (!finished && age > time_limit_s) {
        ::kill(w.pid, SIGKILL);
        w.killed = true;
        finished = true;
      }
      if (finished) {
        const WorkerOutcome o = Reap(w);
        const int t = w.task;
        running.erase(running.begin() + long(i));
        done(t, o);
      } else {
        ++i;
      }
    }
  }
}

}  // namespace lynxstack::trials
