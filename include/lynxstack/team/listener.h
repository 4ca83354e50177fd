#pragma once

// `--red external`: a Unix domain socket in a directory only the user can
// open (StandinsDir, mode 0700), which takes one connection: the script the
// user starts by hand. Once it has connected the socket is removed, so no
// second script can.

#include <string>

#include "lynxstack/team/channel.h"

namespace lynxstack::team {

class UnixListener {
 public:
  UnixListener() = default;
  ~UnixListener();  // closes and removes the socket
  UnixListener(const UnixListener&) = delete;
  UnixListener& operator=(const UnixListener&) = delete;

  bool Listen(const std::string& path, std::string* why);
  // The connection, once one came by `deadline`; then stops listening.
  bool Accept(WallClock::time_point deadline, LineChannel* channel);
  bool listening() const { return fd_ >= 0; }
  const std::string& path() const { return path_; }

 private:
  void Close();
  int fd_ = -1;
  std::string path_;
};

}  // namespace lynxstack::team
