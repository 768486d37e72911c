// kind = "quick_condition": the paper's pipeline (coupling/quick_condition.hpp) with its files:
// result.json, forces.csv, stress.csv, spheres.csv.
#include <cmath>
#include <fmt/format.h>

#include "app/deposition.hpp"
#include "app/drivers.hpp"
#include "app/guards.hpp"
#include "app/result_common.hpp"
#include "core/error.hpp"
#include "coupling/quick_condition.hpp"
#include "dem/packing.hpp"
#include "io/json_out.hpp"
#include "io/spheres_csv.hpp"
#include "lbm/schemes.hpp"
#include "scene/quick_scene.hpp"

namespace qs::app {

RunOutput run_quick(const scene::Reader& reader, const RunOptions& opt) {
  Stopwatch total;
  const scene::SchemeNames names = registered_schemes();
  const auto sc = scene::read_quick_scene(reader, names);
  reader.finish();
  OutputDir out = claim_output(reader, opt);
  Progress progress(opt.quiet);
  std::vector<coupling::Stage> pre;

  // ---- the packing
  Stopwatch sw;
  dem::ContactLaw law{sc.contact.normal_stiffness, sc.contact.damping, sc.contact.tangential_viscosity, sc.contact.friction,
                    dem::contact_scheme(sc.contact.scheme), sc.contact.tangential_stiffness_ratio, sc.contact.tangential_damping};
  dem::SimulationOptions so;
  so.time_step_fraction = sc.contact.time_step_fraction;
  so.gravity = sc.gravity.g;
  const dem::RelaxCriteria crit = relax_criteria(sc.relax);
  dem::Grains grains;
  if (sc.grains_file) {
    const auto rows = io::read_spheres_csv(*sc.grains_file);
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const auto& r = rows[k];
      if (r.z - r.d / 2 < -1e-9 * r.d)
        throw InputError(fmt::format("{}:{}: grain below the floor z = 0 (z = {:g} m, d = {:g} m)",
                                     sc.grains_file->string(), k + 2, r.z, r.d));
      if (r.d > sc.box.lx || r.d > sc.box.ly)
        reader.fail("box.lx", fmt::format("the box is narrower than grain {} (d = {:g} m)", k, r.d));
      grains.add(Vec3(r.x, r.y, std::max(r.z, r.d / 2)), r.d, sc.grains.density);
    }
    // A packing at rest overlaps by its contact force over k_n, far below this for any stiffness
    // that keeps the grains quasi-rigid; deeper overlaps store enough energy to launch grains.
    constexpr double kMaxFileOverlap = 0.01;  // of the smaller diameter
    if (const auto o = dem::deepest_overlap(grains, {sc.box.lx, sc.box.ly}); o && o->fraction > kMaxFileOverlap)
      reader.fail("grains.file",
                  fmt::format("{}: grains {} and {} (rows {} and {}) overlap by {:.3g} % of the smaller diameter "
                              "({:.3g} m; at most {:g} % is a packing at rest): check the file's units (metres) and columns x,y,z,d",
                              sc.grains_file->string(), o->i, o->j, o->i + 2, o->j + 2, 100 * o->fraction, o->depth,
                              100 * kMaxFileOverlap));
    progress.line("quick condition '{}': {} grains from {} (no deposition)", sc.name, rows.size(), sc.grains_file->string());
  } else {
    progress.line("quick condition '{}': depositing {} grains ({:g}-{:g} mm, beta {:g}, {:g})", sc.name, sc.grains.count,
                  sc.grains.d_min * 1e3, sc.grains.d_max * 1e3, sc.grains.beta_a, sc.grains.beta_b);
    const auto dep = deposit(sc.grains, sc.box, sc.contact, sc.relax, sc.gravity.g, progress);
    const auto pos = dep.sim.wrapped_positions();
    for (std::size_t k = 0; k < pos.size(); ++k) grains.add(pos[k], dep.sim.grains().d[k], sc.grains.density);
  }
  pre.push_back({"deposition", sw.seconds(), peak_memory_mib()});

  // ---- the pipeline
  coupling::QuickSpec q;
  q.grains = std::move(grains);
  q.box = {sc.box.lx, sc.box.ly};
  q.law = law;
  q.dem_options = so;
  q.relax = crit;
  q.rho_s = sc.grains.density;
  q.rho_w = sc.fluid.density;
  q.nu = sc.fluid.kinematic_viscosity;
  q.g = sc.gravity.g;
  q.slices = sc.slices.count;
  q.sample_top = sc.sample_top == "highest_grain" ? coupling::SampleTop::highest_grain : coupling::SampleTop::mean_surface;
  q.nodes_per_d_min = sc.nodes_per_d_min;
  warn_if_underresolved(sc.name, sc.nodes_per_d_min, sc.lattice.solid_boundary, "lattice.nodes_per_d_min");
  q.buffer_nodes = sc.buffer_nodes;
  q.schemes = {sc.lattice.collision, sc.lattice.solid_boundary, sc.lattice.pressure_boundary, sc.lattice.precision};
  q.params.tau = sc.lattice.tau;
  q.params.magic = sc.lattice.magic;
  q.params.bulk_tau = sc.lattice.bulk_tau;
  q.steady.max_steps = sc.flow.max_steps;
  q.steady.tolerance = sc.flow.tolerance;
  q.steady.check_every = sc.flow.check_every;
  q.i_max = sc.i_max;
  q.i_steps = sc.i_steps;
  q.i_ref = sc.i_ref;
  q.linearity_factors = sc.linearity;
  q.recompute_forces = sc.recompute_forces;
  q.motion_threshold = sc.motion_threshold;
  q.window_steps = sc.window_steps;
  q.bulk_fraction = sc.bulk_fraction;
  q.ramp_relax_steps = sc.ramp_relax_steps;
  q.bisection_steps = sc.bisection_steps;
  if (sc.grains.density <= sc.fluid.density)
    reader.fail("grains.density", "must exceed fluid.density: grains lighter than water float without seepage");
  const double q_tolerance = q.steady.tolerance;
  const auto R = coupling::run_quick_condition(std::move(q), progress);

  // ---- files
  std::vector<Table> tables;
  {
    std::vector<io::SphereRow> rows;
    for (std::size_t k = 0; k < R.positions.size(); ++k)
      rows.push_back({R.positions[k][0], R.positions[k][1], R.positions[k][2], R.diameters[k]});
    Table f{"forces", {"id", "d", "x", "y", "z", "fx", "fy", "fz", "fz_over_weight"}, {}};
    for (std::size_t k = 0; k < R.positions.size(); ++k) {
      const auto& F = R.reference.force[k];
      f.rows.push_back({double(k), R.diameters[k], R.positions[k][0], R.positions[k][1], R.positions[k][2], F[0], F[1],
                        F[2], F[2] / R.submerged_weight[k]});
    }
    Table s{"stress", {"i", "slice", "z_min", "z_max", "sigma_zz", "sigma_zz_normalized", "weight_above", "moving", "fitted"}, {}};
    for (const auto& p : R.ramp)
      for (std::size_t k = 0; k < p.stress.size(); ++k)
        s.rows.push_back({p.i, double(k), p.stress[k].z_min, p.stress[k].z_max, p.stress[k].sigma_zz,
                          p.stress[k].sigma_zz / R.sigma_bottom_0, p.stress[k].weight_above, p.moving ? 1.0 : 0.0,
                          p.fitted ? 1.0 : 0.0});
    tables.push_back(spheres_table("spheres", rows));
    out.write("spheres.csv", [&](const std::filesystem::path& p) { io::write_spheres_csv(p, rows); });
    out.write("forces.csv", [&](const std::filesystem::path& p) { write_csv(p, f); });
    out.write("stress.csv", [&](const std::filesystem::path& p) { write_csv(p, s); });
    tables.push_back(std::move(f));
    tables.push_back(std::move(s));
  }
  io::Json j = result_header("quick_condition", sc.name, opt, sc.lattice.precision);
  j["critical_gradient"] = R.i_c_intersection;
  j["critical_gradient_spread"] = R.i_c_intersection_spread;
  j["critical_gradient_zero_crossing"] = R.i_c_zero_crossing;
  j["critical_gradient_zero_crossing_spread"] = R.i_c_zero_crossing_spread;
  j["critical_gradient_motion"] = R.i_c_motion;
  j["critical_gradient_motion_bracket"] = {R.i_c_motion_bracket_lo, R.i_c_motion_bracket_hi};
  j["critical_gradient_analytic"] = R.i_c_analytic;
  j["first_grain_motion_gradient"] = R.i_first_grain_motion;
  j["critical_gradient_analytic_geometric"] = R.i_c_analytic_geometric;
  j["critical_gradient_force_balance"] = R.i_c_force_balance;
  j["critical_gradient_assembly_balance"] = R.i_c_assembly_balance;
  j["relative_difference"] = (R.i_c_intersection - R.i_c_analytic) / R.i_c_analytic;
  j["relative_difference_geometric"] = (R.i_c_intersection - R.i_c_analytic_geometric) / R.i_c_analytic_geometric;
  const double bulk_difference = R.bulk.valid ? R.bulk.i_c_local / R.bulk.i_c_analytic - 1 : 0.0;
  if (R.bulk.valid)
    j["bulk_band"] = {{"z_min", R.bulk.z_lo}, {"z_max", R.bulk.z_hi},
                      {"rule", "one d_max above the floor to one d_max below the top of the highest grain"},
                      {"porosity", R.bulk.porosity}, {"gradient_ratio", R.bulk.gradient_ratio},
                      {"critical_gradient_local", R.bulk.i_c_local}, {"critical_gradient_analytic", R.bulk.i_c_analytic},
                      {"relative_difference", bulk_difference}};
  else
    j["bulk_band"] = nullptr;
  j["porosity_lattice"] = R.porosity_lattice;
  j["porosity_geometric"] = R.porosity_geometric;
  j["sample_length"] = R.sample_length;
  j["sample_area"] = R.area;
  j["sample"] = {{"top", sc.sample_top},
                 {"length", R.sample_length},
                 {"grain_top", R.grain_top},
                 {"surface", {{"mean", R.surface.mean}, {"rms", R.surface.rms}, {"min", R.surface.min},
                              {"max", R.surface.max}, {"samples_per_side", R.surface.samples_per_side}}},
                 {"solid_fraction_above", R.solid_above_sample},
                 {"submerged_weight", R.submerged_weight_sample}};
  j["grains"] = R.positions.size();
  j["grains_source"] = sc.grains_file ? sc.grains_file->string() : "deposited (placement " + sc.grains.placement + ")";
  j["contact_scheme"] = sc.contact.scheme;
  j["reference_gradient"] = R.i_ref;
  j["reynolds_at_analytic_gradient"] = R.reynolds_at_analytic;
  j["linearity_deviation"] = {{"total", R.linearity_deviation_total}, {"per_grain", R.linearity_deviation_per_grain}};
  // the stop's estimates are null while no decay has been seen (result files hold finite numbers)
  const auto finite = [](double x) { return std::isfinite(x) ? io::Json(x) : io::Json(nullptr); };
  io::Json lin = io::Json::array();
  for (const auto& c : R.linearity)
    lin.push_back({{"i", c.i}, {"factor", c.i / R.i_ref}, {"total_ratio", c.total_ratio}, {"max_grain_deviation_over_weight", c.max_grain_deviation},
                   {"reynolds", c.reynolds}, {"lbm_steps", c.steps}, {"error_estimate", finite(c.error_estimate)}});
  j["linearity_checks"] = lin;
  const auto& ref = R.reference;
  double W = 0;
  for (double w : R.submerged_weight) W += w;
  j["reference_flow"] = {{"gradient_pa_per_m", ref.gradient}, {"pressure_drop", ref.pressure_drop},
                         {"total_force", {ref.total[0], ref.total[1], ref.total[2]}},
                         {"force_balance_error", std::abs(ref.total[2] - ref.pressure_drop * R.area) / (ref.pressure_drop * R.area)},
                         {"superficial_velocity", ref.superficial_velocity}, {"permeability",
                          ref.superficial_velocity * sc.fluid.density * sc.fluid.kinematic_viscosity / ref.gradient},
                         {"lbm_steps", ref.steps}, {"converged", ref.converged}, {"mach", ref.u_max_lu * std::sqrt(3.0)},
                         {"rho_range", {ref.rho_min, ref.rho_max}},
                         // the stop (lbm/steady.hpp): the change in the last window, and the
                         // extrapolated distance to the steady state it stopped on
                         {"residual", ref.residual}, {"error_estimate", finite(ref.error_estimate)},
                         {"steady_estimate", {{"total_force", finite(ref.total_force_error)},
                                              {"grain_force", finite(ref.grain_force_error)},
                                              {"velocity", finite(ref.velocity_error)},
                                              {"decay_per_window", finite(ref.decay_rate)}, {"window", ref.window},
                                              {"tolerance", q_tolerance}}}};
  j["submerged_weight_total"] = W;
  j["sigma_zz_bottom_at_rest"] = R.sigma_bottom_0;
  io::Json fits = io::Json::array();
  for (const auto& f : R.fits)
    fits.push_back({{"slice", f.slice}, {"z_min", f.z_min}, {"z_max", f.z_max}, {"slope", f.slope},
                    {"intercept", f.intercept}, {"zero_crossing", f.zero_crossing}, {"points_used", f.points_used},
                    {"used", f.used}});
  j["slice_fits"] = fits;
  io::Json ramp = io::Json::array();
  for (const auto& p : R.ramp)
    ramp.push_back({{"i", p.i}, {"moving", p.moving}, {"lifted_fraction", p.lifted_fraction}, {"converged", p.converged}, {"fitted", p.fitted}, {"max_displacement", p.max_displacement},
                    {"dem_steps", p.dem_steps}, {"hydrodynamic_force_z", p.total_force_z}});
  j["ramp"] = ramp;
  j["lattice"] = {{"collision", sc.lattice.collision}, {"tau", sc.lattice.tau}, {"magic", sc.lattice.magic},
                  {"solid_boundary", sc.lattice.solid_boundary}, {"pressure_boundary", sc.lattice.pressure_boundary},
                  {"precision", sc.lattice.precision}, {"nodes_per_d_min", sc.nodes_per_d_min}};
  j["units"] = units_json(R.units);
  io::Json st = io::Json::array();
  for (const auto& s : pre) st.push_back({{"name", s.name}, {"wall_time_s", s.wall_time_s}, {"peak_memory_mib", s.peak_memory_mib}});
  for (const auto& s : R.stages)
    st.push_back({{"name", s.name}, {"wall_time_s", s.wall_time_s}, {"peak_memory_mib", s.peak_memory_mib}});
  j["stages"] = st;
  j["wall_time_s"] = total.seconds();
  write_result(out, j);
  progress.line("critical gradient: {:.4f} (intersection, spread {:.4f}), {:.4f} (zero crossing), {:.4f} (motion); "
                "classical {:.4f} (lattice n = {:.4f}), {:.4f} (geometric n = {:.4f}); intersection/classical - 1 = {:+.2f} %",
                R.i_c_intersection, R.i_c_intersection_spread, R.i_c_zero_crossing, R.i_c_motion, R.i_c_analytic,
                R.porosity_lattice, R.i_c_analytic_geometric, R.porosity_geometric,
                100 * (R.i_c_intersection / R.i_c_analytic - 1));
  progress.line("  seepage force = submerged weight at i = {:.4f} (the sample's, below dL) and {:.4f} (every grain's)",
                R.i_c_force_balance, R.i_c_assembly_balance);
  if (R.bulk.valid)
    progress.line("  bulk band z = {:.3f}-{:.3f} mm: porosity {:.4f}, its gradient {:.4f} x the mean; intersection in the "
                  "band's gradient {:.4f} vs classical {:.4f} for the band ({:+.2f} %)",
                  R.bulk.z_lo * 1e3, R.bulk.z_hi * 1e3, R.bulk.porosity, R.bulk.gradient_ratio, R.bulk.i_c_local,
                  R.bulk.i_c_analytic, 100 * bulk_difference);
  progress.line("  wrote {}", (opt.out_dir / "result.json").string());
  return {std::move(j), std::move(tables)};
}

}  // namespace qs::app
