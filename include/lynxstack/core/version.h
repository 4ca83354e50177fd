#pragma once

namespace lynxstack {

// The project's version, "MAJOR.MINOR.PATCH", as set in the top CMakeLists.txt.
const char* VersionString();

}  // namespace lynxstack
