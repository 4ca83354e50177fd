#pragma once

// Files a simulated run writes: the replay (docs/REPLAY_FORMAT.md) and the
// sensing log that `lynxstack calibrate` reads.

#include <Eigen/Core>
#include <cstddef>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lynxstack/sim/course_sim.h"

namespace lynxstack::sim {

// What a team's controller believed at a tick, for the replay's overlays:
// the turntable's rate and its standard deviation, and the planned grasp
// point (world frame) while an interception has a plan.
struct ReplayBelief {
  std::optional<double> omega_rad_per_s, omega_std_rad_per_s;
  std::optional<Eigen::Vector3d> grasp_W;
  bool empty() const { return !omega_rad_per_s && !grasp_W; }
};

struct ReplayBeliefs {
  ReplayBelief red, blue;
};

// One skill a team ran, for the replay's timeline.
struct ReplaySkill {
  double t_start_s = 0.0, t_end_s = 0.0;
  std::string skill, target;
  bool succeeded = false;
  std::string failure;
};

// Replay, JSON Lines, format "lynxstack-replay" version 2: a header line
// (world description, bodies and their boxes), then one line per control
// tick with every body's pose, both arms' joints and set-points (and, from
// a match, what each controller believed), event lines as they happen,
// each team's skills, and a final line with the score. Written to a file as
// the run goes, or kept in memory and saved (SaveAs) when asked. Throws
// std::runtime_error if the file cannot be written.
class ReplayWriter {
 public:
  static constexpr int kVersion = 2;

  // To the file at `path`.
  ReplayWriter(const std::string& path, const CourseSim& sim);
  // In memory, for SaveAs.
  explicit ReplayWriter(const CourseSim& sim);
  // The poses now, preceded by the events since the previous frame.
  void WriteFrame(const CourseSim& sim, const ReplayBeliefs* beliefs = nullptr);
  // A team's policy and its skills, in order (once, before Finish).
  void WriteSkills(Team team, const std::string& policy, const std::vector<ReplaySkill>& skills);
  // Remaining events and the final line.
  void Finish(const CourseSim& sim);

  // In memory: the frames so far, then each team's skills (red, blue), the
  // remaining events and the final line, to the file at `path`, as if the
  // run ended now. The writer goes on.
  struct TeamSkills {
    std::string policy;
    std::vector<ReplaySkill> skills;
  };
  void SaveAs(const std::string& path, const CourseSim& sim, const TeamSkills& red,
              const TeamSkills& blue) const;

 private:
  std::string EventLines(const CourseSim& sim, std::size_t* written) const;
  std::string path_;  // empty in memory
  std::unique_ptr<std::ostream> out_;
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
