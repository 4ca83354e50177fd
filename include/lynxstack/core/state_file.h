#pragma once

// World-state files: the course's get_object_state() written to JSON,
//   {"units": "mm" | "m",
//    "blocks": [{"name": "cube_static1", "pose": [[r11, r12, r13, x], ... 4 rows]}, ...]}
// with each pose the block's 4x4 world-frame transform, row-major. A file may
// instead hold such an object under the key "final_state" (as `lynxstack sim
// --json` writes it). Other keys are ignored.
//
// Reading validates everything and converts to SI. A rotation must be
// orthonormal to 1e-4 (so that poses printed with four decimals are
// accepted); it is then replaced by the nearest rotation.

#include <stdexcept>
#include <string>
#include <vector>

#include "lynxstack/core/course_world.h"

namespace lynxstack {

// A state file that cannot be read. what() is one line: "SOURCE: WHERE: WHAT",
// e.g. "final.json: blocks[2].pose[1][3]: not a finite number", or for a JSON
// syntax error "final.json:3:17: ...".
class StateFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Parses the text of a state file; `source` names it in error messages.
std::vector<BlockState> ParseStateJson(const std::string& text, const std::string& source);

// Reads and parses the file at `path`.
std::vector<BlockState> ReadStateFile(const std::string& path);

enum class LengthUnit { kMetre, kMillimetre };

// The state as the JSON text above (2-space indented), in the given unit.
std::string StateToJson(const std::vector<BlockState>& blocks, LengthUnit unit);

// Writes StateToJson to `path`; throws std::runtime_error if it cannot.
void WriteStateFile(const std::string& path, const std::vector<BlockState>& blocks,
                    LengthUnit unit);

}  // namespace lynxstack
