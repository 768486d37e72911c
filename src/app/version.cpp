#include "app/drivers.hpp"

namespace qs::app {

// QS_VERSION: the project's version (src/app/CMakeLists.txt); no other source reads it.
std::string version() { return QS_VERSION; }

}  // namespace qs::app
