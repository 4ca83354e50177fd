#pragma once

// Files a simulated run writes: the replay (docs/REPLAY_FORMAT.md) and the
// sensing log that `lynxstack calibrate` reads.

#include <cstddef>
#include <fstream>
#include <string>
#include <vector>

#include "lynxstack/sim/course_sim.h"

namespace lynxstack::sim {

// Replay, JSON Lines, format "lynxstack-replay" version 1: a header line
// (world description, bodies and their boxes), then one line per control
// tick with every body's pose, event lines as they happen, and a final line
// with the score. Throws std::runtime_error if the file cannot be written.
class ReplayWriter {
 public:
  static constexpr int kVersion = 1;

  ReplayWriter(const std::string& path, const CourseSim& sim);
  // The poses now, preceded by the events since the previous frame.
  void WriteFrame(const CourseSim& sim);
  // Remaining events and the final line.
  void Finish(const CourseSim& sim);

 private:
  void WriteEvents(const CourseSim& sim);
  std::string path_;
  std::ofstream out_;
  std::size_t events_written_ = 0;
};

// Sensing log, CSV: '#' comment lines (format, seed, sensing, and the true
// turntable rate and centre), the header `t,name,x,y,z,qw,qx,qy,qz`, then one
// row per sample: capture time (s), world-frame position (m), unit
// quaternion (w >= 0).
class SensingLogWriter {
 public:
  // Comments from the simulation's config (seed, sensing, true turntable).
  SensingLogWriter(const std::string& path, const SimConfig& config);
  // Comment lines given (each written as "# " + line).
  SensingLogWriter(const std::string& path, const std::vector<std::string>& comment_lines);
  void Write(const std::vector<BlockSample>& samples);

 private:
  std::string path_;
  std::ofstream out_;
};

}  // namespace lynxstack::sim
