#include "app/deposition.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"
#include "dem/placement.hpp"
#include "dem/psd.hpp"
#include "dem/relax_progress.hpp"

namespace qs::app {

io::Json finite_or_null(double v) { return std::isfinite(v) ? io::Json(v) : io::Json(nullptr); }

dem::RelaxCriteria relax_criteria(const scene::RelaxSpec& r) {
  return {r.unbalanced_force_ratio, r.kinetic_ratio, r.max_steps, r.check_every};
}

StageReport relax_stage(dem::Simulation& sim, const std::string& name, const dem::RelaxCriteria& c, Progress& progress) {
  Stopwatch sw;
  StageReport s;
  s.name = name;
  s.friction = sim.law().friction;
  const double t0 = sim.time();
  progress.line("{}: friction {:g}, dt {:.4g} s, tolerances {:g} (unbalanced), {:g} (kinetic)", name, s.friction,
                sim.dt(), c.unbalanced_force_ratio, c.kinetic_ratio);
  dem::RelaxProgress rp(c);
  s.relax = sim.relax(c, [&](long long steps, const dem::Equilibrium& e) {
    progress.tick(name, rp.status(steps, e), "{}: step {}, t = {:.4g} s, unbalanced {:.3g}, kinetic {:.3g}, contacts {}",
                  name, steps, sim.time() - t0, e.unbalanced_force_ratio, e.kinetic_ratio, e.contacts);
  });
  progress.tick(name, rp.status(s.relax.steps, s.relax.final, true), "{}: step {}, unbalanced {:.3g}, kinetic {:.3g}",
                name, s.relax.steps, s.relax.final.unbalanced_force_ratio, s.relax.final.kinetic_ratio);
  s.wall_s = sw.seconds();
  s.simulated_s = sim.time() - t0;
  s.memory_mib = peak_memory_mib();
  progress.line("{}: {} after {} steps ({:.4g} s simulated, {:.3g} s wall), unbalanced {:.3g}, kinetic {:.3g}", name,
                s.relax.converged ? "converged" : s.relax.creeping ? "CREEPING, stopped" : "NOT converged", s.relax.steps, s.simulated_s, s.wall_s,
                s.relax.final.unbalanced_force_ratio, s.relax.final.kinetic_ratio);
  if (!s.relax.converged && !s.relax.creeping)
    Progress::warn("{}: equilibrium not reached in relax.max_steps = {}; results are of an unsettled sample", name,
                   c.max_steps);
  return s;
}

io::Json stage_json(const StageReport& s) {
  return {{"name", s.name},
          {"friction", s.friction},
          {"steps", s.relax.steps},
          {"simulated_time_s", s.simulated_s},
          {"wall_time_s", s.wall_s},
          {"peak_memory_mib", s.memory_mib},
          {"converged", s.relax.converged},
          {"unbalanced_force_ratio", finite_or_null(s.relax.final.unbalanced_force_ratio)},
          {"kinetic_ratio", s.relax.final.kinetic_ratio}};
}

namespace {
dem::Grains place(const scene::GrainsSpec& grains, const std::vector<double>& diameters, const scene::BoxSpec& box) {
  if (grains.placement == "grid") return dem::place_on_grid(diameters, grains.density, box.lx, box.ly, grains.seed);
  dem::CloudPlacement cp;
  cp.solid_fraction = grains.cloud_solid_fraction;
  try {
    return dem::place_in_cloud(diameters, grains.density, box.lx, box.ly, grains.seed, cp);
  } catch (const dem::CloudPlacementError& e) {
    throw InputError(fmt::format("grains.cloud_solid_fraction = {:g}: too dense for a random cloud ({}); lower it "
                                 "(deposit.py uses 0.25)",
                                 grains.cloud_solid_fraction, e.what()));
  }
}
}  // namespace

dem::ContactLaw contact_law(const scene::ContactSpec& c, double friction) {
  return {c.normal_stiffness, c.damping, c.tangential_viscosity, friction, c.scheme, c.tangential_stiffness_ratio, c.tangential_damping};
}

Deposition deposit(const scene::GrainsSpec& grains, const scene::BoxSpec& box, const scene::ContactSpec& contact,
                   const scene::RelaxSpec& relax, double gravity, Progress& progress,
                   const std::function<void(const dem::Simulation&)>& on_placed) {
  const dem::BetaGrading grading{grains.d_min, grains.d_max, grains.beta_a, grains.beta_b};
  const auto diameters = dem::sample_diameters(grading, static_cast<std::size_t>(grains.count), grains.seed);
  const dem::ContactLaw law = contact_law(contact, contact.deposition_friction);
  dem::SimulationOptions so;
  so.time_step_fraction = contact.time_step_fraction;
  so.gravity = gravity;
  Deposition d{dem::Simulation(place(grains, diameters, box), dem::Box{box.lx, box.ly}, law, so), {}};
  if (on_placed) on_placed(d.sim);
  dem::RelaxCriteria crit = relax_criteria(relax);
  crit.detect_creep = true;
  // A creeping deposition would run to relax.max_steps and leave a sample that still slides.
  const auto refuse_creep = [&](const StageReport& s, double mu) {
    if (!s.relax.creeping) return;
    throw InputError(fmt::format(
        "{}: the grains creep at friction {:g}: stopped after {:.3g} s simulated, their forces balanced (unbalanced < "
        "{:g} at most checks) while over the last {:g} contact durations the kinetic energy fell only to {:.2g} of its "
        "value (a settling packing loses decades); the contact law contact.scheme = \"{}\" holds no grain at rest on "
        "a slope at this friction: use contact.scheme = \"spring\" (a tangential spring), or "
        "contact.deposition_friction = 0 (a dense sample)",
        s.name, mu, s.simulated_s, crit.unbalanced_force_ratio, 4 * dem::kCreepContactTimes, s.relax.creep_kinetic_decay,
        contact.scheme));
  };
  d.stages.push_back(relax_stage(d.sim, "deposition", crit, progress));
  refuse_creep(d.stages.back(), contact.deposition_friction);
  if (contact.friction != contact.deposition_friction) {
    d.sim.set_friction(contact.friction);
    d.stages.push_back(relax_stage(d.sim, "relax_with_friction", crit, progress));
    refuse_creep(d.stages.back(), contact.friction);
  }
  return d;
}

}  // namespace qs::app
