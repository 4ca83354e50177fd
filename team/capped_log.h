#pragma once

// A team script's log: what the script writes (read from a pipe on a thread
// of its own, so that a script that prints never waits on lynxstack) and
// lynxstack's own lines, each written whole. The script's output is kept up
// to a cap in bytes; the rest is dropped and counted, with one line in the
// log saying so. Cut at a line's end where the script's lines are shorter
// than 64 KiB.

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

namespace lynxstack::team {

class CappedLog {
 public:
  CappedLog() = default;
  ~CappedLog();  // Finish(0)
  CappedLog(const CappedLog&) = delete;
  CappedLog& operator=(const CappedLog&) = delete;

  // Opens (truncates) the file; false with a reason if it cannot.
  bool Open(const std::string& path, std::string* why);
  // Copies what `pipe_fd` gives (it takes the fd) into the log on a thread,
  // keeping at most cap_bytes of it (0: no cap), until every writer has
  // closed the pipe or Finish is called.
  void Drain(int pipe_fd, std::int64_t cap_bytes);
  // Waits up to wait_s for the pipe's end (every writer gone), then copies
  // what is left in it and stops. Idempotent.
  void Finish(double wait_s);

  void WriteLine(const std::string& line);  // appends line + '\n'
  std::int64_t dropped_bytes() const { return dropped_.load(); }
  const std::string& path() const { return path_; }

 private:
  void Run();
  // With mutex_ held: what the pipe has now, into the log. True at the
  // pipe's end.
  bool ReadAvailable();
  void Take(const char* data, std::size_t n);  // the script's bytes, in whole lines
  // One line: kept if its `counted` bytes fit under the cap, else dropped.
  void Line(const char* data, std::size_t n, std::size_t counted);
  void Write(const char* data, std::size_t n);

  std::string path_;
  int fd_ = -1;
  int pipe_fd_ = -1;
  std::int64_t cap_bytes_ = 0;
  std::int64_t kept_ = 0;
  std::string partial_;  // the script's line so far
  std::atomic<std::int64_t> dropped_{0};
  std::atomic<bool> stop_{false};
  std::atomic<bool> done_{false};  // the drain has seen the pipe's end
  std::mutex mutex_;               // the pipe, the line so far and the file: one writer at a time
  std::thread thread_;
};

}  // namespace lynxstack::team
