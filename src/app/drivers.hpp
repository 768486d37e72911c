#pragma once
#include <filesystem>
#include <string>

#include "scene/reader.hpp"

namespace qs::app {

struct RunOptions {
  std::filesystem::path out_dir;  // resolved: --out or out/<scene name>
  std::string scene_name;
  std::string scene_path;
  bool quiet = false;
};

// Each driver validates its scene (Reader::finish() before any long work), runs, writes
// out_dir/result.json and its other files. Errors are thrown (InputError, DivergenceError).
void run_flow(const scene::Reader& scene, const RunOptions& opt);
void run_packing(const scene::Reader& scene, const RunOptions& opt);
void run_quick(const scene::Reader& scene, const RunOptions& opt);
// `quicksand schemes`: every registered collision operator, solid and pressure boundary.
void print_schemes();

}  // namespace qs::app
