#pragma once

// The replay page: a lynxstack replay (docs/REPLAY_FORMAT.md, versions 1 and
// 2) packed small, into one self-contained HTML file with three.js and the
// player inlined (viewer/), that opens from a file:// URL and fetches
// nothing.

#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>

namespace lynxstack::api {

// Reads a replay and packs what the page draws: the header's world, frames
// at `fps` (of the file's control rate) with every pose quantised to 0.1 mm
// and 1/32767 of a quaternion component (int16, base64), the turntable
// angle and each team's belief (float32, base64), the events with the
// placements and drops of the skills lines, and the final score. Throws
// BadInput naming FILE:LINE and what is wrong.
nlohmann::ordered_json PackReplay(const std::string& path, double fps);
// The same for a replay's text read from `in`; `path` names it in messages.
nlohmann::ordered_json PackReplay(std::istream& in, const std::string& path, double fps);

// The page for packed data.
std::string ReplayPage(const nlohmann::ordered_json& packed);

}  // namespace lynxstack::api
