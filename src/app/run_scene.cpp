#include "app/drivers.hpp"
#include "scene/common.hpp"

namespace qs::app {

RunOutput run_scene(const scene::Reader& reader, RunOptions opt) {
  const std::string kind = scene::read_kind(reader);
  opt.scene_name = scene::read_name(reader, "unnamed");
  if (opt.out_dir.empty()) opt.out_dir = std::filesystem::path("out") / opt.scene_name;
  if (kind == "flow") return run_flow(reader, opt);
  if (kind == "packing") return run_packing(reader, opt);
  return run_quick(reader, opt);
}

}  // namespace qs::app
