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
  const std::lock_guard<std::mutex> lock(write_mutex_);
  Write(text.data(), text.size());
}

void CappedLog::Take(const char* data, std::size_t n) {
  partial_.append(data, n);
  // Whole lines (or a long piece of one), each kept while it fits the cap.
  std::size_t end = partial_.rfind('\n');
  end = end == std::string::npos ? (partial_.size() >= kMaxPartialBytes ? partial_.size() : 0)
                                 : end + 1;
  if (end == 0) return;
  const std::lock_guard<std::mutex> lock(write_mutex_);
  std::size_t start = 0;
  while (start < end) {
    std::size_t line_end = partial_.find('\n', start);
    line_end = line_end == std::string::npos || line_end >= end ? end : line_end + 1;
    const std::int64_t length = std::int64_t(line_end - start);
    if (dropped_.load() == 0 && (cap_bytes_ == 0 || kept_ + length <= cap_bytes_)) {
      Write(partial_.data() + start, std::size_t(length));
      kept_ += length;
    } else {
      if (dropped_.load() == 0) {
        const std::string note = "lynxstack: the script's log reached its cap of " +
                                 MegabytesText(cap_bytes_) +
                                 " (--script-log-mb): what it writes from here on is dropped "
                                 "and counted in the result\n";
        Write(note.data(), note.size());
      }
      dropped_ += length;
    }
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
  char chunk[65536];
  int chunks_after_stop = 0;  // a writer that outlived Finish cannot keep it here
  for (;;) {
    const ssize_t n = ::read(pipe_fd_, chunk, sizeof chunk);
    if (n > 0) {
      Take(chunk, std::size_t(n));
      if (stop_.load() && ++chunks_after_stop > 16) break;
      continue;
    }
    if (n == 0) break;  // every writer has closed it
    if (errno == EINTR) continue;
    if (errno != EAGAIN) break;
    if (stop_.load()) break;  // Finish: and nothing is left to read
    pollfd p{pipe_fd_, POLLIN, 0};
    ::poll(&p, 1, kPollMs);
  }
  if (!partial_.empty()) {  // the script's last line, without its end
    Take("\n", 1);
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
