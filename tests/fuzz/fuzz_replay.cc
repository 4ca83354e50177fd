// The replay reader of `lynxstack replay` (PackReplay): throws BadInput
// naming FILE:LINE, or packs data the page can draw.

#include <sstream>

#include "command.h"
#include "fuzz_check.h"
#include "lynxstack/api/replay_page.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lynxstack;
  std::istringstream in(fuzz::Text(data, size));
  try {
    const nlohmann::ordered_json packed = api::PackReplay(in, "fuzz.jsonl", 25.0);
    fuzz::Check(packed.is_object(), "packed replay not an object");
  } catch (const app::BadInput& e) {
    fuzz::Check(std::string(e.what()).rfind("replay: fuzz.jsonl", 0) == 0,
                "a message that does not name the file");
  }
  return 0;
}
