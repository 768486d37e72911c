#include "app/drivers.hpp"
#include "core/error.hpp"

namespace qs::app {
void run_packing(const scene::Reader& scene, const RunOptions&) {
  scene.fail("kind", "'packing' scenes are not built yet in this version");
}
}  // namespace qs::app
