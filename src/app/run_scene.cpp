#include "app/drivers.hpp"

#include <filesystem>

#include <fmt/format.h>

#include "app/result_common.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "scene/common.hpp"

namespace qs::app {

RunOutput run_scene(const scene::Reader& reader, RunOptions opt) {
  const std::string kind = scene::read_kind(reader);
  opt.scene_name = scene::read_name(reader, "unnamed");
  if (opt.out_dir.empty()) opt.out_dir = std::filesystem::path("out") / opt.scene_name;
  // Before any long work: a run that cannot write its results should not start.
  std::error_code ec;
  if (std::filesystem::exists(opt.out_dir) && !std::filesystem::is_directory(opt.out_dir))
    throw InputError(fmt::format("--out {}: is a file, not a folder; give a folder for the results", opt.out_dir.string()));
  if (!opt.dry_run) std::filesystem::create_directories(opt.out_dir, ec);
  if (ec) throw InputError(fmt::format("--out {}: cannot create the folder ({})", opt.out_dir.string(), ec.message()));
  if (opt.resume && kind != "quick_condition")
    throw InputError(fmt::format("--resume: only a quick condition writes checkpoints; this scene is kind = \"{}\"", kind));
  Stopwatch total;
  try {
    if (kind == "flow") return run_flow(reader, opt);
    if (kind == "packing") return run_packing(reader, opt);
    return run_quick(reader, opt);
  } catch (const Interrupted& e) {
    // What was done, as the run printed it; no figure of an unfinished stage.
    io::Json j = result_header(kind, opt.scene_name, opt);
    j["complete"] = false;
    j["interrupted_by"] = e.signal_name();
    j["wall_time_s"] = total.seconds();
    j["progress"] = progress_lines();
    io::write_json(opt.out_dir / "result.json", j);
    throw;
  }
}

}  // namespace qs::app
