#include "lynxstack/core/version.h"

namespace lynxstack {

const char* VersionString() { return LYNXSTACK_VERSION_STRING; }

}  // namespace lynxstack
