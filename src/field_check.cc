#include "lynxstack/core/field_check.h"

#include <cmath>
#include <cstdio>

namespace lynxstack {
namespace {

std::string Number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

}  // namespace

FieldCheck::FieldCheck(std::string* why) : why_(why) {
  if (why_ != nullptr) why_->clear();
}

// The message is built only for the first failure: IsValid runs on hot
// paths (a tracker's every update), where formatting every field cost more
// than the checks.
FieldCheck& FieldCheck::Compare(bool holds, const char* field, double value, const char* relation,
                                double bound) {
  if (!ok_ || holds) return *this;
  return That(false, std::string(field) + " = " + Number(value) + ": must be " + relation + " " +
                         Number(bound));
}

FieldCheck& FieldCheck::Greater(const char* field, double value, double bound) {
  return Compare(value > bound, field, value, ">", bound);
}

FieldCheck& FieldCheck::AtLeast(const char* field, double value, double bound) {
  return Compare(value >= bound, field, value, ">=", bound);
}

FieldCheck& FieldCheck::Below(const char* field, double value, double bound) {
  return Compare(value < bound, field, value, "<", bound);
}

FieldCheck& FieldCheck::AtMost(const char* field, double value, double bound) {
  return Compare(value <= bound, field, value, "<=", bound);
}

FieldCheck& FieldCheck::Finite(const char* field, double value) {
  if (!ok_ || std::isfinite(value)) return *this;
  return That(false, std::string(field) + " = " + Number(value) + ": must be finite");
}

FieldCheck& FieldCheck::That(bool holds, const std::string& message) {
  if (ok_ && !holds) {
    ok_ = false;
    if (why_ != nullptr) *why_ = message;
  }
  return *this;
}

FieldCheck& FieldCheck::Nested(const char* name, bool ok, const std::string& nested_why) {
  if (!ok_ || ok) return *this;
  return That(false, std::string(name) + "." + nested_why);
}

}  // namespace lynxstack
