#pragma once
// Pieces every driver's result.json shares: header (what ran, from where, how), units block,
// stage log; the output folder's claim and the last write.
#include <fmt/format.h>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/drivers.hpp"
#include "app/output_dir.hpp"
#include "core/progress.hpp"
#include "core/units.hpp"
#include "dem/contact_laws.hpp"
#include "io/json_out.hpp"
#include "lbm/registry.hpp"
#include "scene/flow_scene.hpp"

namespace qs::app {

// precision: the lattice's populations ("double" | "float"); the DEM is double throughout.
inline io::Json result_header(const std::string& kind, const std::string& name, const RunOptions& opt,
                              const std::string& precision) {
  io::Json j;
  j["kind"] = kind;
  j["name"] = name;
  j["version"] = version();
  j["commit"] = commit();
  j["scene"] = opt.scene_path;
  j["complete"] = true;  // false in the result an interrupted run leaves (run_scene.cpp)
  j["scene_resolved"] = kResolvedScene;
  j["command"] = opt.command;
  j["threads"] = threads();
  j["precision"] = precision;
  return j;
}

// After the scene is read and checked: the output folder (refused if it holds another run's
// files, unless --overwrite) and scene.resolved.toml, the scene as this run uses it.
inline OutputDir claim_output(const scene::Reader& reader, const RunOptions& opt) {
  std::vector<std::filesystem::path> inputs = reader.input_paths();
  if (!opt.scene_path.empty() && opt.scene_path.front() != '<') inputs.emplace_back(opt.scene_path);  // not "<dict>"
  OutputDir out(opt.out_dir, opt.overwrite, inputs);
  std::string header = fmt::format(
      "# {} as run by quicksand {} ({}): every key with the value used, defaults and --set overrides\n"
      "# included; `quicksand run` on this file reproduces the run.\n",
      opt.scene_path, version(), commit());
  for (const auto& s : opt.sets) header += fmt::format("# --set {}\n", s);
  out.write(kResolvedScene, [&](const std::filesystem::path& p) {
    std::ofstream f(p);
    f << reader.resolved_toml(header);
    if (!f) throw std::runtime_error("cannot write " + p.string());
  });
  return out;
}

// result.json, last (its presence means the run finished): with every warning printed during
// the run and the list of the folder's files.
inline void write_result(OutputDir& out, io::Json& j) {
  j["warnings"] = Progress::warnings();
  std::vector<std::string> files = out.files();
  files.push_back("result.json");
  j["files"] = files;
  out.write("result.json", [&](const std::filesystem::path& p) { io::write_json(p, j); });
}

// The registry's names, for the scene readers (scene/ does not see lbm/).
inline scene::SchemeNames registered_schemes() {
  scene::SchemeNames n;
  for (const auto& i : lbm::registered_schemes()) {
    const std::string name(i.name);
    if (i.kind == "collision") n.collision.push_back(name);
    else if (i.kind == "solid_boundary") n.solid_boundary.push_back(name);
    else n.pressure_boundary.push_back(name);
    if (i.tau_free_steady) n.tau_free_steady.push_back(name);
    if (!i.conserves_mass) n.leaking.push_back(name);
  }
  for (const auto& l : dem::contact_law_keys()) n.contact_laws.push_back({l.name, l.keys});
  return n;
}

inline io::Json units_json(const Units& u) {
  return {{"dx", u.dx()},       {"dt", u.dt()},       {"tau", u.tau()},
          {"nu_lu", u.nu_lu()}, {"pressure_unit", u.pressure_unit()}, {"force_unit", u.force_unit()}};
}

class StageLog {
 public:
  void add(const std::string& name, double seconds) { stages_.push_back({name, seconds, peak_memory_mib()}); }
  io::Json json() const {
    io::Json a = io::Json::array();
    for (const auto& s : stages_) a.push_back({{"name", s.name}, {"wall_time_s", s.t}, {"peak_memory_mib", s.mem}});
    return a;
  }

 private:
  struct S {
    std::string name;
    double t, mem;
  };
  std::vector<S> stages_;
};

}  // namespace qs::app
