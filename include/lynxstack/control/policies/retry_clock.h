#pragma once

// Blocks whose last try failed, and when: the optimal policy leaves each
// one alone for kRetryAfterS after its recorded time. A failure recorded at
// a later time than it happened puts the next try off for longer, at an
// earlier time brings it closer.

#include <map>
#include <string>

namespace lynxstack::control {

inline constexpr double kRetryAfterS = 3.0;

class RetryClock {
 public:
  // Whether `block` may be tried at t_s.
  bool MayTry(const std::string& block, double t_s) const {
    const auto failed = failed_at_s_.find(block);
    return failed == failed_at_s_.end() || !(t_s - failed->second < kRetryAfterS);
  }
  // Records a failure of `block` as at failed_at_s.
  void Failed(const std::string& block, double failed_at_s) { failed_at_s_[block] = failed_at_s; }

 private:
  std::map<std::string, double> failed_at_s_;
};

}  // namespace lynxstack::control
