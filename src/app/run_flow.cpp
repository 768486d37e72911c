#include "app/drivers.hpp"
namespace qs::app {
void run_flow(const scene::Reader& scene, const RunOptions&) { scene.fail("kind", "'flow' not built yet"); }
void print_schemes() {}
}  // namespace qs::app
