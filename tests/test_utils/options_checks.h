#pragma once

// Checks of an options struct's IsValid(why): its defaults are valid, and
// each bad field, set alone, is named at the start of `why` (FieldCheck's
// "field = value: must be ...", nested structs as "name.field").

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace lynxstack::test {

template <typename Options>
struct BadField {
  std::string field;                  // as IsValid names it
  std::function<void(Options&)> set;  // makes it bad
};

template <typename Options>
void ExpectDefaultsValidAndEachBadFieldNamed(const std::vector<BadField<Options>>& cases,
                                             const Options& defaults = Options{}) {
  std::string why = "stale";
  EXPECT_TRUE(defaults.IsValid(&why)) << why;
  EXPECT_EQ(why, "");
  for (const BadField<Options>& c : cases) {
    Options o = defaults;
    c.set(o);
    EXPECT_FALSE(o.IsValid(&why)) << c.field;
    EXPECT_EQ(why.rfind(c.field, 0), 0u) << "expected " << c.field << ", got: " << why;
    EXPECT_FALSE(o.IsValid(nullptr)) << c.field;
  }
}

}  // namespace lynxstack::test
