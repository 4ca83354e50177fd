#pragma once

// A connected stream socket carrying newline-terminated lines, read and
// written against wall-clock deadlines so that a script that stops reading or
// writing can never block lynxstack for longer than the deadline. SIGPIPE is
// never raised (MSG_NOSIGNAL): a closed peer is a status.

#include <chrono>
#include <string>

namespace lynxstack::team {

using WallClock = std::chrono::steady_clock;

class LineChannel {
 public:
  enum class Status { kLine, kTimeout, kClosed, kTooLong };

  LineChannel() = default;
  explicit LineChannel(int fd);  // takes the fd; sets it non-blocking
  ~LineChannel();
  LineChannel(LineChannel&& other) noexcept;
  LineChannel& operator=(LineChannel&& other) noexcept;
  LineChannel(const LineChannel&) = delete;
  LineChannel& operator=(const LineChannel&) = delete;

  bool open() const { return fd_ >= 0; }
  int fd() const { return fd_; }
  void Close();
  // An fd (not taken) that becomes readable when the peer has ended, though
  // the socket may stay open (a process it started holds it): from then on,
  // once nothing is left to read, the channel reads as closed.
  void WatchEnd(int fd) { end_fd_ = fd; }

  // The next line (without its newline), waiting until `deadline` at most.
  // kTooLong: a line beyond max_bytes (the rest of it is skipped).
  Status ReadLine(WallClock::time_point deadline, std::size_t max_bytes, std::string* line);
  // True when a whole line is already buffered, the socket is readable or
  // the peer has ended (WatchEnd).
  bool Readable();
  // Writes `text` entirely, or false at the deadline or when the peer closed.
  bool Write(const std::string& text, WallClock::time_point deadline);

 private:
  bool Ended() const;  // the WatchEnd fd is readable
  int fd_ = -1;
  int end_fd_ = -1;
  std::string buffer_;
  bool skipping_ = false;  // inside a line that was too long
};

}  // namespace lynxstack::team
