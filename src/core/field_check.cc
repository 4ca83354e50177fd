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

FieldCheck& FieldCheck::Compare(bool holds, const char* field, double value, const char* relation,
                                double bound) {
  return That(holds, std::string(field) + " = " + Number(value) + ": must be " + relation + " " +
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
  return That(std::isfinite(value),
              std::string(field) + " = " + Number(value) + ": must be finite");
}

FieldCheck& FieldCheck::That(bool holds, const std::string& message) {
  if (ok_ && !holds) {
    ok_ = false;
    if (why_ != nullptr) *why_ = message;
  }
  return *this;
}

FieldCheck& FieldCheck::Nested(const char* name, bool ok, const std::string& nested_why) {
  return That(ok, std::string(name) + "." + nested_why);
}

}  // namespace lynxstack
