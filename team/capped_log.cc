#include "capped_log.h"

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

namespace lynxstack::team {
namespace {

// A line the script has not ended yet is written once it is this long.
constexpr std::size_t kMaxPartialBytes = 64 * 1024;
// How often the drain looks for Finish while the pipe is quiet.
constexpr int kPollMs = 50;

std::string MegabytesText(std::int64_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g MB", double(bytes) / 1e6);
  return text;
}

}  // namespace

CappedLog::~CappedLog() {
  Finish(0.0);
  if (fd_ >= 0) ::close(fd_);
}

bool CappedLog::Open(const std::string& path, std::string* why) {
  path_ = path;
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    *why = "cannot write the script's log " + path + ": " + std::strerror(errno);
    return false;
  }
  return true;
}

void CappedLog::Write(const char* data, std::size_t n) {
  if (fd_ < 0) return;
  while (n > 0) {
    const ssize_t w = ::write(fd_, data, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return;  // a full disk: the log is best effort
    data += w;
    n -= std::size_t(w);
  }
}

void CappedLog::WriteLine(const std::string& line) {
  const std::string text = line + "\n";
  const std::lock_guard<std::mutex> lock(mutex_);
  // What the script wrote before this line comes before it in the log.
  ReadAvailable();
  Write(text.data(), text.size());
}

bool CappedLog::ReadAvailable() {
  if (pipe_fd_ < 0) return false;
  char chunk[65536];
  for (int chunks = 0; chunks < 16; ++chunks) {  // a pipe's worth, then the others' turn
    const ssize_t n = ::read(pipe_fd_, chunk, sizeof chunk);
    if (n > 0) {
      Take(chunk, std::size_t(n));
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    return n == 0 || errno != EAGAIN;  // the end (every writer closed), or a broken pipe
  }
  return false;
}

void CappedLog::Line(const char* data, std::size_t n, std::size_t counted) {
  const std::int64_t length = std::int64_t(counted);
  if (dropped_.load() == 0 && (cap_bytes_ == 0 || kept_ + length <= cap_bytes_)) {
    Write(data, n);
    kept_ += length;
    return;
  }
  if (dropped_.load() == 0) {
    const std::string note = "lynxstack: the script's log reached its cap of " +
                             MegabytesText(cap_bytes_) +
                             " (--script-log-mb): what it writes from here on is dropped and "
                             "counted in the result\n";
    Write(note.data(), note.size());
  }
  dropped_ += length;
}

void CappedLog::Take(const char* data, std::size_t n) {
  partial_.append(data, n);
  // Whole lines (or a long piece of one), each kept while it fits the cap.
  std::size_t end = partial_.rfind('\n');
  end = end == std::string::npos ? (partial_.size() >= kMaxPartialBytes ? partial_.size() : 0)
                                 : end + 1;
  for (std::size_t start = 0; start < end;) {
    std::size_t line_end = partial_.find('\n', start);
    line_end = line_end == std::string::npos || line_end >= end ? end : line_end + 1;
    Line(partial_.data() + start, line_end - start, line_end - start);
    start = line_end;
  }
  partial_.erase(0, end);
}

void CappedLog::Drain(int pipe_fd, std::int64_t cap_bytes) {
  pipe_fd_ = pipe_fd;
  cap_bytes_ = cap_bytes;
  ::fcntl(pipe_fd_, F_SETFL, ::fcntl(pipe_fd_, F_GETFL) | O_NONBLOCK);
  thread_ = std::thread([this] { Run(); });
}

void CappedLog::Run() {
  for (;;) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      // Finish: one more pipe's worth at most (a writer that outlived the
      // stop cannot keep the drain here).
      if (ReadAvailable() || stop_.load()) break;
    }
    pollfd p{pipe_fd_, POLLIN, 0};
    ::poll(&p, 1, kPollMs);
  }
  const std::lock_guard<std::mutex> lock(mutex_);
  if (!partial_.empty()) {  // the script's last line, without its end: ended here, not counted
    partial_.push_back('\n');
    Line(partial_.data(), partial_.size(), partial_.size() - 1);
    partial_.clear();
  }
  done_ = true;
}

void CappedLog::Finish(double wait_s) {
  if (!thread_.joinable()) return;
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(wait_s);
  // The drain ends by itself at the pipe's end; past wait_s it is told to.
  while (!done_.load() && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  stop_ = true;
  thread_.join();
  ::close(pipe_fd_);
  pipe_fd_ = -1;
}

}  // namespace lynxstack::team
