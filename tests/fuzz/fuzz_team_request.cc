// The team channel's request parser (team/request.h), which reads whatever
// a team script writes. It returns false with a one-line reason, or a request
// whose fields hold what its op needs: a known op, a colour that is red or
// blue, a sleep in [0, 1e6] s, a text within its bound, vectors whose entries
// are numbers or NaN (a null).

#include <cmath>

#include "fuzz_check.h"
#include "lynxstack/team/request.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lynxstack::team;
  using lynxstack::fuzz::Check;
  Request r;
  std::string why;
  if (!ParseRequest(lynxstack::fuzz::Text(data, size), &r, &why)) {
    Check(!why.empty() && why.find('\n') == std::string::npos, "a reason of one line");
    return 0;
  }
  Check(int(r.op) >= 0 && int(r.op) < kNumOps, "an op out of range");
  Check(std::string(ToString(r.op)) != "unknown", "an op without a name");
  if (r.op == Op::kHello || r.op == Op::kArm) {
    Check(r.text == "red" || r.text == "blue", "a colour not red or blue");
  }
  if (r.op == Op::kSleep) {
    Check(std::isfinite(r.seconds) && r.seconds >= 0.0 && r.seconds <= 1e6, "a bad sleep");
  }
  Check(r.text.size() <= 500, "a text beyond its bound");
  return 0;
}
