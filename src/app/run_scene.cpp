#include "app/drivers.hpp"
#include "app/result_common.hpp"
#include "core/progress.hpp"
#include "scene/catalog.hpp"
#include "scene/common.hpp"

namespace qs::app {

RunOutput run_scene(const scene::Reader& reader, RunOptions opt) {
  const std::string kind = scene::read_kind(reader);
  // Before any key is read: a typo is reported as one, not as the required key it leaves missing.
  reader.check_known(scene::known_keys(scene::key_reference(kind, registered_schemes())));
  Progress::clear_warnings();
  opt.scene_name = scene::read_name(reader, kind);
  if (opt.out_dir.empty()) opt.out_dir = std::filesystem::path("out") / opt.scene_name;
  if (kind == "flow") return run_flow(reader, opt);
  if (kind == "packing") return run_packing(reader, opt);
  return run_quick(reader, opt);
}

}  // namespace qs::app
