#pragma once

// Options checks that name the field that is wrong, its value and the bound
// it breaks, as Ceres' OPTION_GT does: "window_s = -1: must be > 0". Each
// options struct's IsValid(why) is a list of them:
//
//   FieldCheck check(why);
//   check.Greater("window_s", window_s, 0.0).Finite("window_s", window_s);
//   check.AtLeast("max_iterations", max_iterations, 1);
//   return check.Nested("fit", fit.IsValid(&sub), sub).ok();
//
// The first failure is kept and the later checks do nothing, so `why` says
// the first thing wrong. NaN fails every comparison.

#include <string>

namespace lynxstack {

class FieldCheck {
 public:
  // why may be null; it is cleared when everything holds.
  explicit FieldCheck(std::string* why);

  FieldCheck& Greater(const char* field, double value, double bound);  // value > bound
  FieldCheck& AtLeast(const char* field, double value, double bound);  // value >= bound
  FieldCheck& Below(const char* field, double value, double bound);    // value < bound
  FieldCheck& AtMost(const char* field, double value, double bound);   // value <= bound
  FieldCheck& Finite(const char* field, double value);
  // Any other condition, with its own message ("field = ...: must ...").
  FieldCheck& That(bool holds, const std::string& message);
  // A nested struct's own check: its message prefixed with "name.".
  FieldCheck& Nested(const char* name, bool ok, const std::string& nested_why);

  bool ok() const { return ok_; }

 private:
  FieldCheck& Compare(bool holds, const char* field, double value, const char* relation,
                      double bound);
  std::string* why_;
  bool ok_ = true;
};

}  // namespace lynxstack
