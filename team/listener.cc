#include "lynxstack/team/listener.h"

#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace lynxstack::team {

UnixListener::~UnixListener() { Close(); }

void UnixListener::Close() {
  if (fd_ >= 0) {
    ::close(fd_);
    ::unlink(path_.c_str());
  }
  fd_ = -1;
}

bool UnixListener::Listen(const std::string& path, std::string* why) {
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  if (path.size() >= sizeof address.sun_path) {
    *why = "the socket's path is too long: " + path;
    return false;
  }
  std::memcpy(address.sun_path, path.c_str(), path.size() + 1);
  fd_ = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (fd_ < 0 || ::bind(fd_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 ||
      ::listen(fd_, 1) != 0) {
    *why = "cannot listen on " + path + ": " + std::strerror(errno);
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    return false;
  }
  path_ = path;
  return true;
}

bool UnixListener::Accept(WallClock::time_point deadline, LineChannel* channel) {
  while (fd_ >= 0) {
    const int fd = ::accept4(fd_, nullptr, nullptr, SOCK_CLOEXEC);
    if (fd >= 0) {
      *channel = LineChannel(fd);
      Close();
      return true;
    }
    if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) return false;
    const auto left = deadline - WallClock::now();
    if (left <= WallClock::duration::zero()) return false;
    pollfd p{fd_, POLLIN, 0};
    ::poll(&p, 1, int(std::chrono::ceil<std::chrono::milliseconds>(left).count()));
  }
  return false;
}

}  // namespace lynxstack::team
