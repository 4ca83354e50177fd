#pragma once

// The Python side of a team script's match: lynxstack's stand-ins for the
// course's `arm_controller` and for `rospy`, the channel module they share
// and the launcher that runs the script (team/python), compiled into
// lynxstack so that an installed binary needs no files. Each script gets a
// private copy in a fresh directory only the user can open.

#include <string>

namespace lynxstack::team {

inline constexpr const char* kLauncherFile = "lynxstack_launch.py";

class StandinsDir {
 public:
  StandinsDir() = default;
  ~StandinsDir();  // removes the directory and what it holds
  StandinsDir(const StandinsDir&) = delete;
  StandinsDir& operator=(const StandinsDir&) = delete;

  // mkdtemp under $TMPDIR (or /tmp), mode 0700, and the stand-ins in it.
  bool Create(std::string* why);
  const std::string& path() const { return path_; }
  std::string launcher() const { return path_ + "/" + kLauncherFile; }

 private:
  std::string path_;
};

}  // namespace lynxstack::team
