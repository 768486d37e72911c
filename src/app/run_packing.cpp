// kind = "packing": sample the grading, place dilute on a grid, deposit under gravity (with
// contact.deposition_friction), switch to contact.friction and relax again, then measure.
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <vector>

#include "app/deposition.hpp"
#include "app/guards.hpp"
#include "app/drivers.hpp"
#include "app/result_common.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "dem/packing.hpp"
#include "dem/placement.hpp"
#include "dem/psd.hpp"
#include "dem/simulation.hpp"
#include "io/json_out.hpp"
#include "io/spheres_csv.hpp"
#include "io/vtk.hpp"
#include "scene/packing_scene.hpp"

namespace qs::app {
namespace {

io::Json mat_json(const Mat3& m) {
  io::Json a = io::Json::array();
  for (int r = 0; r < 3; ++r) a.push_back({m(r, 0), m(r, 1), m(r, 2)});
  return a;
}

std::vector<io::SphereRow> rows(const dem::Simulation& sim) {
  const auto x = sim.wrapped_positions();
  std::vector<io::SphereRow> out;
  out.reserve(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) out.push_back({x[i].x(), x[i].y(), x[i].z(), sim.grains().d[i]});
  return out;
}

// The effective tangential regularization over the contacts (dem/schemes/linear_dashpot_coulomb.hpp):
// eta_eff = min(eta, cap_fraction m_t / dt), m_t the contact point's sliding mass.
io::Json tangential_regularization(const dem::Simulation& sim, double eta) {
  const auto& g = sim.grains();
  double eta_min = std::numeric_limits<double>::infinity(), eta_max = 0.0;
  for (const auto& c : sim.contacts()) {
    auto inv = [&](int k) { const double r = 0.5 * g.d[k]; return 1.0 / g.m[k] + r * r / g.inertia[k]; };
    const double mt = 1.0 / (inv(c.i) + (c.j >= 0 ? inv(c.j) : 0.0));
    const double e = std::min(eta, dem::kEtaCapFraction * mt / sim.dt());
    eta_min = std::min(eta_min, e);
    eta_max = std::max(eta_max, e);
  }
  return {{"eta", eta},
          {"cap_fraction", dem::kEtaCapFraction},
          {"eta_effective_min", finite_or_null(eta_min)},
          {"eta_effective_max", eta_max},
          {"rule", "eta_eff = min(eta, cap_fraction * m_t / dt), m_t the sliding mass of the contact point "
                   "(1/m_t = sum 1/m + r^2/I): the explicit viscous branch can remove at most cap_fraction of the "
                   "sliding velocity per step"}};
}

// Porosity, coordination, height and the stresses (Eq. 1) of the packing at rest.
void add_packing_metrics(io::Json& j, const dem::Simulation& sim, const dem::PackingMetrics& pm, int slices) {
  const double height = pm.height;
  const auto profile = sim.stress_profile(slices, 0.0, height);
  const auto whole = sim.stress_profile(1, 0.0, height).front();
  j["porosity"] = pm.porosity;
  j["porosity_band"] = {{"z_min", pm.band_lo}, {"z_max", pm.band_hi}, {"rule", pm.band_rule}};
  j["porosity_whole"] = pm.porosity_whole;
  j["coordination"] = pm.coordination;
  j["coordination_mechanical"] = pm.coordination_mechanical;
  j["rattlers"] = pm.rattlers;
  j["grain_contacts"] = pm.grain_contacts;
  j["floor_contacts"] = pm.floor_contacts;
  j["height"] = height;
  j["free_surface"] = pm.surface;
  io::Json prof = io::Json::array();
  for (const auto& s : profile)
    prof.push_back({{"z_min", s.z_min}, {"z_max", s.z_max}, {"sigma_zz", s.sigma_zz}, {"weight_above", s.weight_above}});
  j["stress_profile"] = prof;
  j["stress_tensor"] = mat_json(sim.stress_tensor(0.0, height));
  j["stress_whole"] = {{"z_min", 0.0}, {"z_max", height}, {"sigma_zz", whole.sigma_zz}, {"weight_above", whole.weight_above}};
  j["stress_convention"] = "Eq. 1 with the total contact force (normal + tangential) on i and the branch from j to i; "
                           "compression positive; floor contacts included; slices split each branch by length";
}

// The DEM run: equilibrium, steps and times, the contact law and its time step, the grading.
void add_dem_run(io::Json& j, const scene::PackingScene& sc, const dem::Simulation& sim, const std::vector<StageReport>& stages) {
  const dem::Equilibrium eq = sim.equilibrium();
  const dem::RelaxCriteria crit = relax_criteria(sc.relax);
  const dem::BetaGrading grading{sc.grains.d_min, sc.grains.d_max, sc.grains.beta_a, sc.grains.beta_b};
  const std::vector<double> diameters(sim.grains().d.begin(), sim.grains().d.end());
  j["unbalanced_force_ratio"] = finite_or_null(eq.unbalanced_force_ratio);
  j["kinetic_ratio"] = eq.kinetic_ratio;
  long long steps = 0;
  for (const auto& s : stages) steps += s.relax.steps;
  j["steps"] = steps;
  j["deposition_steps"] = stages.front().relax.steps;
  j["deposition_time_s"] = stages.front().simulated_s;
  j["simulated_time_s"] = sim.time();
  j["time_step"] = {{"dt", sim.dt()},
                    {"contact_duration", sim.contact_duration()},
                    {"fraction", sc.contact.time_step_fraction},
                    {"rule", "dt = fraction * pi sqrt(m_red / k_n), m_red of the two lightest grains"}};
  j["tangential_regularization"] = tangential_regularization(sim, sc.contact.tangential_viscosity);
  j["contact"] = {{"scheme", sc.contact.scheme},
                  {"tangential_stiffness_ratio", sc.contact.tangential_stiffness_ratio},
                  {"tangential_damping", sc.contact.tangential_damping},
                  {"normal_stiffness", sc.contact.normal_stiffness},
                  {"damping", sc.contact.damping},
                  {"restitution", std::exp(-M_PI * sc.contact.damping / std::sqrt(1.0 - sc.contact.damping * sc.contact.damping))},
                  {"tangential_viscosity", sc.contact.tangential_viscosity},
                  {"friction", sc.contact.friction},
                  {"deposition_friction", sc.contact.deposition_friction}};
  j["tolerances"] = {{"unbalanced_force_ratio", crit.unbalanced_force_ratio}, {"kinetic_ratio", crit.kinetic_ratio}};
  j["grains"] = {{"count", sc.grains.count},
                 {"d_min", sc.grains.d_min},
                 {"d_max", sc.grains.d_max},
                 {"beta_a", sc.grains.beta_a},
                 {"beta_b", sc.grains.beta_b},
                 {"density", sc.grains.density},
                 {"seed", sc.grains.seed},
                 {"placement", sc.grains.placement},
                 {"grading_ks_distance", dem::grading_ks_distance(grading, diameters)},
                 {"volume_weighted_effective_size", dem::volume_weighted_effective_size(diameters)}};
  j["box"] = {{"lx", sc.box.lx}, {"ly", sc.box.ly}};
}

// spheres.csv (and its table) and grains.vtp with the grains' velocities.
void write_grains(OutputDir& out, std::vector<Table>& tables, const dem::Simulation& sim) {
  const auto& g = sim.grains();
  tables.push_back(spheres_table("spheres", rows(sim)));
  out.write("spheres.csv", [&](const std::filesystem::path& p) { io::write_spheres_csv(p, sphere_rows(tables.back())); });
  std::vector<double> dvals(g.d.begin(), g.d.end()), vel, omega;
  for (std::size_t i = 0; i < g.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      vel.push_back(g.v[i][k]);
      omega.push_back(g.w[i][k]);
    }
  out.write("grains.vtp", [&](const std::filesystem::path& p) {
    io::write_points_vtp(p, sim.wrapped_positions(),
                         {{"diameter", 1, dvals}, {"velocity", 3, vel}, {"angular_velocity", 3, omega}});
  });
}

}  // namespace

RunOutput run_packing(const scene::Reader& scene, const RunOptions& opt) {
  Stopwatch total;
  const scene::PackingScene sc = scene::read_packing_scene(scene, registered_schemes());
  if (!(sc.gravity.g > 0.0)) scene.fail("gravity.g", "must be > 0 for a deposition");
  refuse_implausible_grain_size(scene, sc.grains.d_min, sc.grains.d_max, "grains.d_min", "grains.d_max");
  scene.finish();
  if (opt.dry_run) {  // no lattice: nothing to plan beyond what the scene says
    fmt::print("{}: dry run (nothing is run)\n  {} grains, {:g}-{:g} mm, box {:g} x {:g} mm; no lattice; the "
               "deposition runs to equilibrium or relax.max_steps = {} DEM steps (not estimated)\n",
               sc.name, sc.grains.count, sc.grains.d_min * 1e3, sc.grains.d_max * 1e3, sc.box.lx * 1e3, sc.box.ly * 1e3,
               sc.relax.max_steps);
    return {};
  }
  OutputDir out = claim_output(scene, opt);
  Progress progress(opt.quiet);
  std::vector<Table> tables;

  auto dep = deposit(sc.grains, sc.box, sc.contact, sc.relax, sc.gravity.g, progress, [&](const dem::Simulation& placed) {
    tables.push_back(spheres_table("initial_spheres", rows(placed)));
    out.write("initial_spheres.csv",
              [&](const std::filesystem::path& p) { io::write_spheres_csv(p, sphere_rows(tables.back())); });
    progress.line("packing '{}': {} grains, {:g}-{:g} mm, box {:g} x {:g} mm, initial top {:.4g} mm", sc.name,
                  sc.grains.count, sc.grains.d_min * 1e3, sc.grains.d_max * 1e3, sc.box.lx * 1e3, sc.box.ly * 1e3,
                  placed.top() * 1e3);
  });
  dem::Simulation& sim = dep.sim;
  const std::vector<StageReport>& stages = dep.stages;

  Stopwatch sw_out;
  const dem::PackingMetrics pm = dem::measure_packing(sim);
  io::Json j = result_header("packing", sc.name, opt, "double");
  j["converged"] = stages.back().relax.converged;
  add_packing_metrics(j, sim, pm, sc.slices.count);
  add_dem_run(j, sc, sim, stages);
  io::Json st = io::Json::array();
  for (const auto& s : stages) st.push_back(stage_json(s));
  write_grains(out, tables, sim);
  st.push_back({{"name", "measure_and_write"}, {"wall_time_s", sw_out.seconds()}, {"peak_memory_mib", peak_memory_mib()}});
  j["stages"] = st;
  j["wall_time_s"] = total.seconds();
  write_result(out, j);
  progress.line("porosity {:.4f} (bulk band {:.3g}-{:.3g} mm), coordination {:.3f}, height {:.4g} mm, wrote {}",
                pm.porosity, pm.band_lo * 1e3, pm.band_hi * 1e3, pm.coordination, pm.height * 1e3, opt.out_dir.string());
  return {std::move(j), std::move(tables)};
}

}  // namespace qs::app
