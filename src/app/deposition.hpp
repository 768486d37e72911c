#pragma once
// The deposition sequence shared by the packing and quick-condition drivers: sample the grading,
// place the grains (grains.placement: a dilute grid, or a random cloud; a cloud too dense to place
// is an InputError naming grains.cloud_solid_fraction), deposit under gravity with
// contact.deposition_friction, then switch to contact.friction and relax again (when the two differ).
#include <functional>
#include <string>
#include <vector>

#include "core/progress.hpp"
#include "dem/simulation.hpp"
#include "io/json_out.hpp"
#include "scene/packing_scene.hpp"

namespace qs::app {

struct StageReport {
  std::string name;
  double friction = 0.0;
  dem::RelaxResult relax;
  double wall_s = 0.0, simulated_s = 0.0, memory_mib = 0.0;
};

io::Json finite_or_null(double v);
io::Json stage_json(const StageReport& s);
dem::RelaxCriteria relax_criteria(const scene::RelaxSpec& r);
// The scene's [contact] as dem's law, at the given friction (deposition's or the sample's).
dem::ContactLaw contact_law(const scene::ContactSpec& c, double friction);
StageReport relax_stage(dem::Simulation& sim, const std::string& name, const dem::RelaxCriteria& c, Progress& progress);

struct Deposition {
  dem::Simulation sim;
  std::vector<StageReport> stages;
};

// `on_placed` sees the dilute placement before the first step (e.g. to write it).
Deposition deposit(const scene::GrainsSpec& grains, const scene::BoxSpec& box, const scene::ContactSpec& contact,
                   const scene::RelaxSpec& relax, double gravity, Progress& progress,
                   const std::function<void(const dem::Simulation&)>& on_placed = {});

}  // namespace qs::app
