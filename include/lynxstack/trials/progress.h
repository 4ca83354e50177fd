#pragma once

// Progress of a batch on stderr: on a terminal a bar redrawn in place with
// the rate and the time left; otherwise a plain line every twentieth of the
// batch (and at the end), so logs stay readable.

#include <chrono>
#include <cstdio>
#include <string>

namespace lynxstack::trials {

class Progress {
 public:
  // total: the trials to run; out: where to draw (stderr); noun: what they
  // are ("trials", "games").
  Progress(int total, std::FILE* out, std::string noun = "trials");
  void Done(int done);  // trials finished so far
  void Finish();
  // The text of one update: "[#####.....] 12/50  0.9 trials/s  0:42 left".
  static std::string Line(int done, int total, double elapsed_s, int width,
                          const std::string& noun = "trials");

 private:
  int total_;
  std::string noun_;
  std::FILE* out_;
  bool tty_;
  int last_line_at_ = 0;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace lynxstack::trials
