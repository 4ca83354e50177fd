// Worker processes: the same results for any number of jobs, and a task
// that crashes, hangs, throws or exits is recorded as such while the rest
// of the batch goes on.
#include "lynxstack/trials/worker_pool.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "lynxstack/core/stop_request.h"
#include "lynxstack/trials/run_trial.h"

namespace lynxstack::trials {
namespace {

using Status = WorkerOutcome::Status;

std::map<int, WorkerOutcome> RunAll(const std::vector<int>& tasks, int jobs, double limit_s,
                                    const std::function<std::string(int)>& task) {
  std::map<int, WorkerOutcome> out;
  RunInWorkers(tasks, jobs, limit_s, task, [&](int i, const WorkerOutcome& o) {
    EXPECT_EQ(out.count(i), 0u) << "task " << i << " reported twice";
    out[i] = o;
  });
  return out;
}

// A stop request (Ctrl-C in the Python module) kills the running workers
// and reaps them before Stopped is thrown: no task is reported after it, no
// child process is left.
TEST(RunInWorkers, StopsOnRequestAndLeavesNoWorkerBehind) {
  std::vector<int> tasks;
  for (int i = 0; i < 6; ++i) tasks.push_back(i);
  std::vector<int> reported;
  ClearStopRequest();
  EXPECT_THROW(RunInWorkers(
                   tasks, 3, 60.0,
                   [](int i) {
                     if (i > 0) ::sleep(30);  // what the stop must cut short
                     return std::to_string(i);
                   },
                   [&](int i, const WorkerOutcome&) {
                     reported.push_back(i);
                     RequestStop();  // as the signal handler would
                   }),
               Stopped);
  ClearStopRequest();
  EXPECT_EQ(reported, std::vector<int>{0});
  errno = 0;
  EXPECT_EQ(::waitpid(-1, nullptr, WNOHANG), -1);  // no child at all
  EXPECT_EQ(errno, ECHILD);
}

TEST(RunInWorkers, GivesEveryTasksOwnResultForAnyNumberOfJobs) {
  std::vector<int> tasks;
  for (int i = 0; i < 40; ++i) tasks.push_back(i);
  // Output larger than a pipe's buffer, so the parent must read while the
  // worker writes.
  const auto task = [](int i) { return std::to_string(i * i) + std::string(100000, 'x'); };
  for (const int jobs : {1, 2, 5}) {
    const std::map<int, WorkerOutcome> out = RunAll(tasks, jobs, 60.0, task);
    ASSERT_EQ(out.size(), tasks.size()) << jobs;
    for (const int i : tasks) {
      EXPECT_EQ(out.at(i).status, Status::kOk) << i;
      EXPECT_EQ(out.at(i).output, task(i)) << i;
    }
  }
}

TEST(RunInWorkers, RecordsCrashesHangsThrowsAndExitsAndGoesOn) {
  const auto task = [](int i) -> std::string {
    switch (i) {
      case 1:
        ::raise(SIGSEGV);
        break;
      case 2:
        for (;;) ::pause();  // hangs
      case 3:
        throw std::runtime_error("no plan");
      case 4:
        ::_exit(3);
      default:
        break;
    }
    return "fine " + std::to_string(i);
  };
  const std::map<int, WorkerOutcome> out = RunAll({0, 1, 2, 3, 4, 5}, 2, 1.0, task);
  ASSERT_EQ(out.size(), 6u);
  EXPECT_EQ(out.at(0).status, Status::kOk);
  EXPECT_EQ(out.at(1).status, Status::kCrashed);
  // SIGSEGV ("signal 11"), or SIGABRT when AddressSanitizer catches it first.
  EXPECT_EQ(out.at(1).detail.rfind("signal ", 0), 0u) << out.at(1).detail;
  EXPECT_EQ(out.at(2).status, Status::kTimeout);
  EXPECT_GE(out.at(2).wall_time_s, 1.0);
  EXPECT_EQ(out.at(3).status, Status::kFailed);
  EXPECT_EQ(out.at(3).detail, "no plan");
  EXPECT_EQ(out.at(4).status, Status::kFailed);
  EXPECT_NE(out.at(4).detail.find("status 3"), std::string::npos) << out.at(4).detail;
  EXPECT_EQ(out.at(5).output, "fine 5");
}

TEST(Shard, SlicesCoverTheBatchOnceInOrderAndDifferByAtMostOne) {
  for (int trials = 1; trials <= 60; ++trials) {
    for (int n = 1; n <= trials; ++n) {
      int next = 0, smallest = trials, largest = 0;
      for (int k = 0; k < n; ++k) {
        const ShardRange s = Shard(trials, k, n);
        EXPECT_EQ(s.begin, next) << trials << " " << k << "/" << n;
        next = s.end;
        smallest = std::min(smallest, s.end - s.begin);
        largest = std::max(largest, s.end - s.begin);
      }
      EXPECT_EQ(next, trials);
      EXPECT_LE(largest - smallest, 1);
      EXPECT_GE(smallest, 1);
    }
  }
}

}  // namespace
}  // namespace lynxstack::trials
