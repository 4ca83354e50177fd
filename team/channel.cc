#include "lynxstack/team/channel.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>

namespace lynxstack::team {
namespace {

int MillisecondsUntil(WallClock::time_point deadline) {
  const auto left = deadline - WallClock::now();
  if (left <= WallClock::duration::zero()) return 0;
  // Rounded up, so that a wait never ends before its deadline.
  return int(std::chrono::ceil<std::chrono::milliseconds>(left).count());
}

}  // namespace

LineChannel::LineChannel(int fd) : fd_(fd) {
  const int flags = ::fcntl(fd_, F_GETFL);
  ::fcntl(fd_, F_SETFL, flags | O_NONBLOCK);
}

LineChannel::~LineChannel() { Close(); }

LineChannel::LineChannel(LineChannel&& other) noexcept
    : fd_(other.fd_),
      end_fd_(other.end_fd_),
      buffer_(std::move(other.buffer_)),
      skipping_(other.skipping_) {
  other.fd_ = -1;
  other.end_fd_ = -1;
}

LineChannel& LineChannel::operator=(LineChannel&& other) noexcept {
  if (this != &other) {
    Close();
    fd_ = other.fd_;
    end_fd_ = other.end_fd_;
    buffer_ = std::move(other.buffer_);
    skipping_ = other.skipping_;
    other.fd_ = -1;
    other.end_fd_ = -1;
  }
  return *this;
}

void LineChannel::Close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  end_fd_ = -1;
}

bool LineChannel::Ended() const {
  if (end_fd_ < 0) return false;
  pollfd p{end_fd_, POLLIN, 0};
  return ::poll(&p, 1, 0) > 0;
}

bool LineChannel::Readable() {
  if (fd_ < 0) return false;
  if (buffer_.find('\n') != std::string::npos) return true;
  pollfd p{fd_, POLLIN, 0};
  return ::poll(&p, 1, 0) > 0 || Ended();
}

LineChannel::Status LineChannel::ReadLine(WallClock::time_point deadline, std::size_t max_bytes,
                                          std::string* line) {
  if (fd_ < 0) return Status::kClosed;
  for (;;) {
    const std::size_t newline = buffer_.find('\n');
    if (newline != std::string::npos) {
      const bool too_long = skipping_ || newline > max_bytes;
      *line = buffer_.substr(0, too_long ? 0 : newline);
      buffer_.erase(0, newline + 1);
      skipping_ = false;
      if (too_long) return Status::kTooLong;
      return Status::kLine;
    }
    if (buffer_.size() > max_bytes) {  // keep reading, but not keeping
      buffer_.clear();
      skipping_ = true;
    }
    pollfd p[2] = {{fd_, POLLIN, 0}, {end_fd_, POLLIN, 0}};
    const int ready = ::poll(p, end_fd_ >= 0 ? 2 : 1, MillisecondsUntil(deadline));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) return Status::kTimeout;
    if (p[0].revents == 0) return Status::kClosed;  // the peer ended; nothing left to read
    char chunk[4096];
    const ssize_t n = ::recv(fd_, chunk, sizeof chunk, 0);
    if (n < 0 && (errno == EINTR || errno == EAGAIN || errno == EWOULDBLOCK)) continue;
    if (n <= 0) return Status::kClosed;
    buffer_.append(chunk, std::size_t(n));
  }
}

bool LineChannel::Write(const std::string& text, WallClock::time_point deadline) {
  std::size_t done = 0;
  while (fd_ >= 0 && done < text.size()) {
    const ssize_t n = ::send(fd_, text.data() + done, text.size() - done, MSG_NOSIGNAL);
    if (n > 0) {
      done += std::size_t(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      pollfd p{fd_, POLLOUT, 0};
      if (::poll(&p, 1, MillisecondsUntil(deadline)) <= 0) return false;
      continue;
    }
    return false;  // EPIPE, ECONNRESET: the script is gone
  }
  return done == text.size();
}

}  // namespace lynxstack::team
