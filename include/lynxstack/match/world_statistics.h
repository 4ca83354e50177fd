#pragma once

// Each team's statistics as the world saw them, whatever plays it (a
// built-in policy or a script, which reports no skills): measured by the
// match from the simulator's ground truth and contact events, beside the
// policies' own counts (control::PolicyStatistics).
//
// A hold is the time a block is between both fingers of an arm (the
// simulator's grasp event to its release), a contact lost for less than
// kWorldFlickerS not ending it. A grasp is a hold in which the block rose
// kWorldLiftM above where it was when the fingers closed: lifted off its
// support. Once let go, a lifted block is watched for kWorldSettleS (a block
// let go 5 cm up lands within 0.1 s): if it fell more than kWorldDropM below
// where it was let go, it was dropped; otherwise, if its centre is then in
// the team's goal box (the referee's InGoalBox), it was placed on the goal.
// If the other arm touched it in that time, what became of it is not
// counted to either; taken up again by the same arm, it was neither. A
// block lifted while both arms' fingers are on it is a grasp of neither
// until one lets go; an arm that takes a block from the other's fingers
// measures its lift from where the first took it. A block out of play is
// the arm's that touched it last (within kWorldKnockWindowS, and after any
// knock of the `knock` fault); a scoring block's time is forgotten when it
// leaves the goal box.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "lynxstack/core/referee.h"
#include "lynxstack/sim/course_sim.h"

namespace lynxstack::match {

inline constexpr double kWorldFlickerS = 0.1;
inline constexpr double kWorldLiftM = 0.005;
inline constexpr double kWorldSettleS = 0.3;
// A block's edge: a place may let go a centimetre above its support.
inline constexpr double kWorldDropM = 0.020;
// An out-of-play block is the last arm's to touch it within this long before.
inline constexpr double kWorldKnockWindowS = 3.0;

struct ScoringBlockTime {
  std::string block;
  // When the team's arm last let it go (lifted) to end in its goal box,
  // placed or dropped there; none if it came there otherwise (pushed).
  std::optional<double> t_s;
};

struct WorldStatistics {
  int grasps = 0;                         // lifted holds
  int turntable_grasps = 0;               // of those, of a block that was on the turntable
  int goal_places = 0;                    // lifted blocks let go that came to rest in its goal box
  int drops = 0;                          // lifted blocks let go that fell
  int knocked_out = 0;                    // blocks out of play that its arm touched last
  int arm_contacts = 0;                   // times the two arms began touching (the same for both)
  std::vector<ScoringBlockTime> scoring;  // each block it scores, in the score's order
};

// Follows a match tick by tick (Update after each CourseSim::Step).
class WorldTally {
 public:
  void Update(const sim::CourseSim& world);
  // What `team` did so far; a block let go and still watched is judged on
  // what is known now (one still held is a grasp, not yet a place or a drop).
  WorldStatistics Result(Team team, const MatchScore& score) const;

 private:
  struct Hold {
    int arm = 0;  // 0 red, 1 blue
    std::size_t block = 0;
    double z0_m = 0.0;  // where the block was when the fingers closed
    bool on_turntable = false;
    bool lifted = false;
    std::optional<double> released_s;  // let go (perhaps a flicker, within kWorldFlickerS)
    double z_released_m = 0.0;
    double z_min_after_m = 0.0;  // lowest since it was let go
    bool judged = false;         // dropped or placed decided (kWorldSettleS after the release)
  };
  void OnGrasp(int arm, std::size_t block, double t_s, const std::vector<BlockState>& blocks);
  void Judge(Hold& hold, const std::vector<BlockState>& blocks,
             const std::vector<std::array<double, 2>>& touches);
  bool HeldByOther(const Hold& hold) const;  // the other arm's fingers on it too

  std::size_t events_seen_ = 0;
  std::vector<Hold> holds_;
  std::array<WorldStatistics, 2> stats_;
  // Per team, per block: when it was last let go to end in the goal box.
  std::array<std::vector<std::optional<double>>, 2> last_in_goal_s_;
  std::vector<std::string> names_;
  std::vector<BlockState> blocks_;  // the world at the last Update
  std::vector<std::array<double, 2>> touches_;
  std::vector<double> knocked_s_;  // per block: the knock fault's last strike
};

}  // namespace lynxstack::match
