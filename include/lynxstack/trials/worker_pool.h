#pragma once

// Runs tasks each in a forked worker process, at most `jobs` at a time.
// Processes, not threads: Ipopt's MUMPS is not thread-safe, and a task that
// crashes or hangs takes down only its own process. The parent only forks,
// waits and reads; it runs no solver itself, so every worker starts from
// the same state whatever the number of jobs.

#include <functional>
#include <string>
#include <vector>

namespace lynxstack::trials {

struct WorkerOutcome {
  enum class Status { kOk, kTimeout, kCrashed, kFailed };
  Status status = Status::kOk;
  std::string output;  // what the task returned (kOk only)
  std::string detail;  // "signal 11 (Segmentation fault)", the exception, ...
  double wall_time_s = 0.0;
};

// task(i) for each i in `tasks`, each in its own process; a task that has
// not finished after time_limit_s of wall time is killed (SIGKILL).
// done(i, outcome) is called in this process as each finishes, in the
// order they finish. A task that throws is kFailed with the exception's
// message. On a stop request (core/stop_request.h) the running workers are
// killed and reaped, and Stopped is thrown.
void RunInWorkers(const std::vector<int>& tasks, int jobs, double time_limit_s,
                  const std::function<std::string(int)>& task,
                  const std::function<void(int, const WorkerOutcome&)>& done);

}  // namespace lynxstack::trials
