#pragma once
// Pieces every driver's result.json shares: header, units block, stage log.
#include <string>
#include <vector>

#include "app/drivers.hpp"
#include "core/progress.hpp"
#include "core/units.hpp"
#include "io/json_out.hpp"
#include "lbm/schemes.hpp"
#include "scene/flow_scene.hpp"

namespace qs::app {

inline io::Json result_header(const std::string& kind, const std::string& name, const RunOptions& opt) {
  io::Json j;
  j["kind"] = kind;
  j["name"] = name;
  j["version"] = version();
  j["commit"] = commit();
  j["scene"] = opt.scene_path;
  j["complete"] = true;  // false in the result an interrupted run leaves (run_scene.cpp)
  return j;
}

// The registry's names, for the scene readers (scene/ does not see lbm/).
inline scene::SchemeNames registered_schemes() {
  return {lbm::names(lbm::infos(lbm::Collisions{})), lbm::names(lbm::infos(lbm::SolidBoundaries{})),
          lbm::names(lbm::infos(lbm::PressureBoundaries{}))};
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
