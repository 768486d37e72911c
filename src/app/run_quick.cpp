#include "app/drivers.hpp"
#include "core/error.hpp"

namespace qs::app {
void run_quick(const scene::Reader& scene, const RunOptions&) {
  scene.fail("kind", "'quick_condition' scenes are not built yet in this version");
}
}  // namespace qs::app
