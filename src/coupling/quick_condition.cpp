#include "coupling/quick_condition.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numeric>

#include "core/error.hpp"
#include "dem/relax_progress.hpp"

namespace qs::coupling {

bool line_intersection(const std::vector<double>& a, const std::vector<double>& b, double& x, double& y) {
  // Normal equations of min sum (b_k x - y + a_k)^2 in (x, y).
  const double n = double(a.size());
  double sb = 0, sbb = 0, sa = 0, sab = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    sb += b[k];
    sbb += b[k] * b[k];
    sa += a[k];
    sab += a[k] * b[k];
  }
  const double det = n * sbb - sb * sb;  // n^2 var(b)
  if (!(std::abs(det) > 1e-300) || a.size() < 2) return false;
  x = (sb * sa - n * sab) / det;
  y = (sa + sb * x) / n;
  return true;
}

BulkBand bulk_band(const std::vector<Vec3>& positions, const std::vector<double>& diameters,
                   const std::vector<double>& fz, double area, double z_lo, double z_hi, double rho_s,
                   double rho_w, double g, double i_ref, double i_c_intersection) {
  BulkBand b;
  b.z_lo = z_lo;
  b.z_hi = z_hi;
  if (!(z_hi > z_lo) || !(area > 0) || !(i_ref > 0)) return b;
  double solid = 0, force = 0;
  for (std::size_t k = 0; k < positions.size(); ++k) {
    const double r = 0.5 * diameters[k];
    const double v = geometry::sphere_volume_in_slab({positions[k], r}, z_lo, z_hi);
    solid += v;
    force += fz[k] * v / (4.0 / 3.0 * M_PI * r * r * r);
  }
  const double volume = area * (z_hi - z_lo);
  b.valid = true;
  b.porosity = 1 - solid / volume;
  b.gradient_ratio = force / (rho_w * g * i_ref * volume);
  b.i_c_analytic = (rho_s - rho_w) * (1 - b.porosity) / rho_w;
  b.i_c_local = i_c_intersection * b.gradient_ratio;
  return b;
}

BedLattice bed_lattice(double lx, double ly, double d_min, double grain_top, double nodes_per_d_min, int buffer_nodes) {
  BedLattice L;
  geometry::Grid& grid = L.grid;
  grid.nx = std::max(4, int(std::lround(lx * nodes_per_d_min / d_min)));
  grid.dx = lx / grid.nx;
  grid.ny = std::max(4, int(std::lround(ly / grid.dx)));
  if (std::abs(grid.ny * grid.dx - ly) > 1e-6 * ly)
    throw InputError(fmt::format("box.ly = {:g} m is not a whole number of lattice spacings (dx = lx/{} = {:g} m); "
                                 "use a box with ly/lx rational at this resolution",
                                 ly, grid.nx, grid.dx));
  const int n_slab = int(std::ceil(grain_top / grid.dx - 1e-9));
  const int b = std::max(2, buffer_nodes);
  grid.nz = n_slab + 2 * b;
  grid.origin = Vec3(0, 0, -b * grid.dx);
  grid.periodic = {true, true, false};
  L.slab_lo = b;
  L.slab_hi = b + n_slab;
  return L;
}

namespace {

// The share of the worst-case half-node shell above which the lattice porosity is reported as off
// the geometric one (see the lattice stage).
constexpr double kPorosityShellShare = 0.1;

void add_stage(QuickResult& r, const std::string& name, const Stopwatch& sw) {
  r.stages.push_back({name, sw.seconds(), peak_memory_mib()});
}

double mean(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / double(v.size()); }
double stdev(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  const double m = mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / double(v.size() - 1));
}

std::vector<dem::SliceStress> average(const std::vector<std::vector<dem::SliceStress>>& samples) {
  std::vector<dem::SliceStress> out = samples.front();
  for (auto& s : out) {
    s.sigma = Mat3::Zero();
    s.sigma_zz = 0;
    s.weight_above = 0;
  }
  for (const auto& smp : samples)
    for (std::size_t k = 0; k < out.size(); ++k) {
      out[k].sigma += smp[k].sigma / double(samples.size());
      out[k].sigma_zz += smp[k].sigma_zz / double(samples.size());
      out[k].weight_above += smp[k].weight_above / double(samples.size());
    }
  return out;
}

}  // namespace

QuickResult run_quick_condition(QuickSpec sp, Progress& pr) {
  QuickResult R;
  const std::size_t N = sp.grains.size();
  const double gamma_w = sp.rho_w * sp.g;
  double d_min = 1e300, d_sum = 0, vol = 0;
  for (std::size_t k = 0; k < N; ++k) {
    const double d = sp.grains.d[k];
    d_min = std::min(d_min, d);
    d_sum += d;
    const double V = M_PI * d * d * d / 6;
    vol += V;
    R.diameters.push_back(d);
    // Submerged weight: the lattice pressure is the excess over hydrostatic, so buoyancy is not
    // in the LBM forces; it enters here, as (rho_s - rho_w) V g.
    R.submerged_weight.push_back((sp.rho_s - sp.rho_w) * V * sp.g);
  }
  const double W_total = std::accumulate(R.submerged_weight.begin(), R.submerged_weight.end(), 0.0);

  // ---- 1. the sample at rest under its submerged weight (i = 0)
  Stopwatch sw;
  dem::Simulation sim(std::move(sp.grains), sp.box, sp.law, sp.dem_options);
  std::vector<Vec3> weight(N);
  for (std::size_t k = 0; k < N; ++k) weight[k] = Vec3(0, 0, -R.submerged_weight[k]);
  sim.set_body_forces(weight);
  dem::RelaxProgress rp0(sp.relax);
  auto rel0 = sim.relax(sp.relax, [&](long long steps, const dem::Equilibrium& e) {
    pr.tick("dem_rest", rp0.status(steps, e), "  dem relax at i = 0: step {:>8}  unbalanced {:.2e}  kinetic {:.2e}", steps,
            e.unbalanced_force_ratio, e.kinetic_ratio);
  });
  pr.tick("dem_rest", rp0.status(rel0.steps, rel0.final, true), "  dem relax at i = 0: step {:>8}  unbalanced {:.2e}  kinetic {:.2e}",
          rel0.steps, rel0.final.unbalanced_force_ratio, rel0.final.kinetic_ratio);
  R.rest_converged = rel0.converged;
  if (!rel0.converged)
    Progress::warn("the sample did not reach equilibrium under its submerged weight in {} steps (unbalanced {:.2e})",
                   rel0.steps, rel0.final.unbalanced_force_ratio);
  sim.set_reference();
  const double H = sim.top();
  R.grain_top = H;
  R.positions = sim.wrapped_positions();
  R.area = sp.box.lx * sp.box.ly;
  std::vector<geometry::Sphere> spheres;
  for (std::size_t k = 0; k < N; ++k) spheres.push_back({R.positions[k], R.diameters[k] / 2});
  // The surface sampled at d_min/32: its mean converges as the spacing squared away from the
  // grains' rims, 1e-4 d_min here.
  R.surface = geometry::surface_profile(spheres, sp.box.lx, sp.box.ly, d_min / 32);
  R.sample_length = sp.sample_top == SampleTop::mean_surface ? R.surface.mean : H;
  double solid_in = 0;
  for (const auto& s : spheres) solid_in += geometry::sphere_volume_in_slab(s, 0.0, R.sample_length);
  R.solid_above_sample = 1 - solid_in / vol;
  R.submerged_weight_sample = (sp.rho_s - sp.rho_w) * sp.g * solid_in;
  R.porosity_geometric = 1 - solid_in / (R.area * R.sample_length);
  add_stage(R, "dem_rest", sw);
  pr.line("  sample at rest: {} grains, top of the highest at {:.4g} mm ({} DEM steps); free surface at {:.4g} mm "
          "(mean, rms roughness {:.3g} mm)",
          N, H * 1e3, rel0.steps, R.surface.mean * 1e3, R.surface.rms * 1e3);
  pr.line("  sample length dL = {:.4g} mm ({}): {:.2f} % of the grains' volume above it",
          R.sample_length * 1e3, sp.sample_top == SampleTop::mean_surface ? "mean free surface" : "top of the highest grain",
          100 * R.solid_above_sample);
  if (R.surface.open_fraction > 0 && sp.sample_top == SampleTop::mean_surface)
    Progress::warn("the free surface reaches the floor over {:.3g} % of the area (columns with no grain above them: "
                   "straight channels through the sample, as in a lattice-aligned array); the mean free surface counts "
                   "them at z = 0, so dL = {:.4g} mm is short of the sample: use sample.top = \"highest_grain\"",
                   100 * R.surface.open_fraction, R.sample_length * 1e3);

  // ---- 2. the lattice: a slab holding every grain, [0, n_slab dx) (dL <= n_slab dx), between fluid layers and Zou-He faces
  sw = Stopwatch();
  const BedLattice lat = bed_lattice(sp.box.lx, sp.box.ly, d_min, H, sp.nodes_per_d_min, sp.buffer_nodes);
  const geometry::Grid& grid = lat.grid;
  const int n_slab = lat.slab_hi - lat.slab_lo;
  const int b = lat.slab_lo;
  // The drive (a body force over the slab [0, n_slab dx), which holds every grain) is set so that
  // the drop across the slab is dp = i gamma_w dL: FixedBed's gradient is dp over the slab.
  const double slab_length = n_slab * grid.dx;
  const double to_slab = R.sample_length / slab_length;
  FixedBedSpec fb;
  fb.spheres = spheres;
  fb.grid = grid;
  fb.slab_lo = b;
  fb.slab_hi = b + n_slab;
  fb.schemes = sp.schemes;
  fb.params = sp.params;
  fb.rho = sp.rho_w;
  fb.nu = sp.nu;
  fb.steady = sp.steady;
  if (!(fb.steady.velocity_tolerance > 0)) fb.steady.velocity_tolerance = 10 * fb.steady.tolerance;
  FixedBed bed(std::move(fb));
  R.units = bed.units();
  R.porosity_lattice = bed.lattice_porosity(0.0, R.sample_length);
  add_stage(R, "lattice", sw);
  // A sphere's nodes miss or add at most a half-node shell, 3 (1 - n) / N of the porosity at N nodes
  // per diameter; grains at random offsets cancel that to far below a tenth of it (the paper
  // scene: 3e-4), grains aligned with the lattice (a cubic array on the nodes) do not.
  const double n_nodes = d_min / grid.dx;
  const double porosity_bound = kPorosityShellShare * 3 * (1 - R.porosity_geometric) / n_nodes;
  if (std::abs(R.porosity_lattice - R.porosity_geometric) > porosity_bound)
    Progress::warn("the lattice porosity {:.4f} differs from the geometric {:.4f} by more than {:.3g} (a tenth of "
                   "the half-node shell at {:.1f} nodes per d_min): grains aligned with the lattice or under-resolved; "
                   "the classical i_c of the two differ by {:.2g} %: raise lattice.nodes_per_d_min or offset the grains",
                   R.porosity_lattice, R.porosity_geometric, porosity_bound, n_nodes,
                   100 * std::abs(R.porosity_geometric - R.porosity_lattice) / (1 - R.porosity_geometric));
  pr.line("  lattice {} x {} x {} ({} fluid nodes), dx = {:.4g} m ({:.1f} nodes per d_min), slab {:.4g} mm; "
          "sample porosity {:.4f} (lattice) {:.4f} (geometric)",
          grid.nx, grid.ny, grid.nz, bed.topology().size(), grid.dx, d_min / grid.dx, slab_length * 1e3,
          R.porosity_lattice, R.porosity_geometric);

  // ---- 3. seepage forces at the reference gradient, and the proportionality check
  // The lattice is weakly compressible: the drive builds lattice density differences up to about
  // 3 G_lu n_slab, and the physical gradients (i ~ 1) would make them O(1) at tau ~ 1. Stokes flow
  // is linear, so the reference is solved at a gradient small enough for that bound to be
  // `reference_density_variation`, and the ramp scales it.
  sw = Stopwatch();
  // Below tau = 1 the velocity of a given G_lu grows as 1/nu_lu, and with it the lattice Reynolds
  // number u d / nu_lu as 1/nu_lu^2 (x100 at tau = 0.55): the drive shrinks by nu_lu^2 there, so
  // that the reference flow is as close to Stokes flow as at tau = 1 (and the ramp's linear scaling
  // as exact) whatever tau is chosen for convergence.
  const double nu_ratio = std::min(1.0, bed.units().nu_lu() / (0.5 / 3.0));
  R.i_ref = sp.i_ref > 0 ? sp.i_ref
                         : bed.units().force_density_to_si(sp.reference_density_variation * nu_ratio * nu_ratio /
                                                           (3.0 * n_slab)) /
                               (gamma_w * to_slab);
  pr.line("  lbm at the reference gradient i = {:.4g}", R.i_ref);
  R.reference = bed.solve(R.i_ref * gamma_w * to_slab, pr, sp.reference_hooks, "lbm_reference");
  if (sp.keep_fields) R.reference_fields = bed.fields();
  if (!R.reference.converged)
    Progress::warn("the reference flow did not converge in {} steps (residual {:.2e}); raise flow.max_steps",
                   R.reference.steps, R.reference.residual);
  pr.line("    {} steps, {:.1f} s, sum Fz / (dp A) = {:.6f}, max|u| = {:.2e} lu, rho in [{:.6f}, {:.6f}]; distance to the "
          "steady state {:.1e} (extrapolated, decay {:.3f} per {}-step window)",
          R.reference.steps, R.reference.wall_time_s, R.reference.total[2] / (R.reference.pressure_drop * R.area),
          R.reference.u_max_lu, R.reference.rho_min, R.reference.rho_max, R.reference.error_estimate,
          R.reference.decay_rate, R.reference.window);
  add_stage(R, "lbm_reference", sw);
  sw = Stopwatch();
  for (double factor : sp.linearity_factors) {
    const double i = factor * R.i_ref;
    pr.line("  lbm linearity check at i = {:.4g} ({:g} x reference)", i, factor);
    const auto s = bed.solve(i * gamma_w * to_slab, pr, {}, fmt::format("lbm_linearity_{:g}x", factor));
    LinearityCheck c;
    c.i = i;
    c.steps = s.steps;
    c.error_estimate = s.error_estimate;
    const double scale = i / R.i_ref;
    c.total_ratio = s.total[2] / (scale * R.reference.total[2]);
    std::size_t worst = 0;
    for (std::size_t k = 0; k < N; ++k) {
      const double dev = std::abs(s.force[k][2] - scale * R.reference.force[k][2]) / R.submerged_weight[k];
      if (dev > c.max_grain_deviation) {
        c.max_grain_deviation = dev;
        worst = k;
      }
    }
    pr.line("    worst grain {}: Fz {:.4e} N vs {:.4e} N scaled from the reference (W' = {:.4e} N)", worst,
            s.force[worst][2], scale * R.reference.force[worst][2], R.submerged_weight[worst]);
    c.reynolds = s.superficial_velocity * d_sum / double(N) / sp.nu;
    R.linearity_deviation_total = std::max(R.linearity_deviation_total, std::abs(c.total_ratio - 1));
    // per grain: relative to the grain's own expected force (force over weight at gradient i)
    double dev = 0;
    for (std::size_t k = 0; k < N; ++k) {
      const double expect = scale * R.reference.force[k][2];
      if (std::abs(expect) > 1e-3 * R.submerged_weight[k] * i)
        dev = std::max(dev, std::abs(s.force[k][2] - expect) / std::abs(expect));
    }
    R.linearity_deviation_per_grain = std::max(R.linearity_deviation_per_grain, dev);
    pr.line("    total ratio {:.6f}, max per-grain deviation {:.2e} W', Re = {:.3g}", c.total_ratio,
            c.max_grain_deviation, c.reynolds);
    R.linearity.push_back(c);
  }
  add_stage(R, "lbm_linearity", sw);

  // ---- 4. the ramp
  sw = Stopwatch();
  const double thr = sp.motion_threshold * d_min;
  auto forces_at = [&](double i) {
    std::vector<Vec3> f(N);
    if (sp.recompute_forces && i > 0) {
      const auto s = bed.solve(i * gamma_w * to_slab, pr, {}, fmt::format("lbm_ramp_i{:.4g}", i));
      for (std::size_t k = 0; k < N; ++k) f[k] = weight[k] + s.force[k];
    } else {
      for (std::size_t k = 0; k < N; ++k) f[k] = weight[k] + (i / R.i_ref) * R.reference.force[k];
    }
    return f;
  };
  // One gradient: relax; static if no grain moved beyond the threshold, else average a window.
  auto evaluate = [&](dem::Simulation& s, double i) {
    RampPoint p;
    p.i = i;
    const auto f = forces_at(i);
    for (std::size_t k = 0; k < N; ++k) p.total_force_z += f[k][2] - weight[k][2];
    s.set_body_forces(f);
    // Relax in windows; stop early once the bulk has moved (it will not settle: the frozen
    // seepage forces exceed the weight).
    auto lifted = [&](const dem::Simulation& ss) {
      std::size_t n = 0;
      for (const auto& d : ss.displacement()) n += d.norm() > thr;
      return double(n) / double(N);
    };
    const long long every = std::max<long long>(1, sp.relax.check_every);
    const long long cap = std::min<long long>(sp.relax.max_steps, sp.ramp_relax_steps);
    while (p.dem_steps < cap) {
      s.run(every);
      p.dem_steps += every;
      if (lifted(s) > sp.bulk_fraction) break;
      const auto e = s.equilibrium();
      if (e.unbalanced_force_ratio < sp.relax.unbalanced_force_ratio && e.kinetic_ratio < sp.relax.kinetic_ratio) {
        p.converged = true;
        break;
      }
    }
    p.max_displacement = s.max_displacement();
    p.lifted_fraction = lifted(s);
    p.moving = p.lifted_fraction > sp.bulk_fraction;
    if (!p.moving) {
      p.stress = s.stress_profile(sp.slices, 0.0, R.sample_length);
    } else {
      std::vector<std::vector<dem::SliceStress>> samples;
      s.run(sp.window_steps, [&](const dem::Simulation& ss) { samples.push_back(ss.stress_profile(sp.slices, 0.0, R.sample_length)); },
            std::max<long long>(1, sp.window_steps / 200));
      p.dem_steps += sp.window_steps;
      p.max_displacement = s.max_displacement();
      p.stress = average(samples);
    }
    if (sp.keep_ramp_grains) {
      p.grains.positions = s.wrapped_positions();
      p.grains.displacement = s.displacement();
      for (std::size_t k = 0; k < N; ++k) {
        p.grains.force.push_back(f[k] - weight[k]);
        const double z = p.grains.positions[k][2];
        double szz = 0;
        for (const auto& sl : p.stress)
          if (z >= sl.z_min && z < sl.z_max) szz = sl.sigma_zz;
        p.grains.sigma_zz.push_back(szz);
      }
    }
    return p;
  };
  dem::Simulation last_static = sim;
  double i_static = 0, i_moving = -1;
  for (int k = 0; k < sp.i_steps; ++k) {
    const double i = sp.i_steps > 1 ? sp.i_max * k / (sp.i_steps - 1) : 0.0;
    RampPoint p = evaluate(sim, i);
    pr.step("ramp",
            {k + 1, double(k + 1) / sp.i_steps, double(sp.i_steps - k - 1), fmt::format("i = {:g} in {} gradients", sp.i_max, sp.i_steps),
             {{"i", i}, {"moving", p.moving ? 1.0 : 0.0}, {"lifted_fraction", p.lifted_fraction},
              {"max_displacement_d_min", p.max_displacement / d_min}, {"dem_steps", double(p.dem_steps)},
              {"sigma_zz_bottom", p.stress.front().sigma_zz}}},
            "  i = {:6.3f}: {}  moved {:5.1f}% of grains, max displacement {:.2e} d_min, {} DEM steps, bottom sigma_zz {:.4g} Pa",
            i, p.moving ? "MOVING" : (p.converged ? "static" : "static (relax cap)"), 100 * p.lifted_fraction,
            p.max_displacement / d_min, p.dem_steps, p.stress.front().sigma_zz);
    if (p.lifted_fraction > 0 && std::isnan(R.i_first_grain_motion)) R.i_first_grain_motion = i;
    if (!p.moving) {
      last_static = sim;
      i_static = i;
    } else if (i_moving < 0) {
      i_moving = i;
    }
    R.ramp.push_back(std::move(p));
  }
  add_stage(R, "dem_ramp", sw);

  // ---- 5. detectors
  sw = Stopwatch();
  R.sigma_bottom_0 = R.ramp.front().stress.front().sigma_zz;
  if (!(R.sigma_bottom_0 > 0)) throw std::runtime_error("no compressive stress at the bottom of the sample at i = 0");
  // motion onset, refined by bisection between the last static and the first moving gradient
  if (i_moving > 0) {
    double lo = i_static, hi = i_moving;
    for (int it = 0; it < sp.bisection_steps; ++it) {
      const double mid = 0.5 * (lo + hi);
      dem::Simulation trial = last_static;
      RampPoint p = evaluate(trial, mid);
      pr.step("onset_bisection",
              {it + 1, double(it + 1) / sp.bisection_steps, double(sp.bisection_steps - it - 1),
               fmt::format("{} bisections", sp.bisection_steps), {{"i", mid}, {"moving", p.moving ? 1.0 : 0.0}}},
              "  onset bisection i = {:.4f}: {}", mid, p.moving ? "moving" : "static");
      if (p.moving) hi = mid;
      else {
        lo = mid;
        last_static = std::move(trial);
      }
    }
    R.i_c_motion_bracket_lo = lo;
    R.i_c_motion_bracket_hi = hi;
    R.i_c_motion = 0.5 * (lo + hi);
  } else {
    Progress::warn("no bulk motion up to the ramp's last gradient i = {:g} (more than {:g} % of the grains moving): "
                   "critical_gradient_motion is null; raise gradient.max (the classical i_c of this sample is {:.3g})",
                   sp.i_max, 100 * sp.bulk_fraction, (sp.rho_s - sp.rho_w) * (1 - R.porosity_geometric) / sp.rho_w);
  }
  // Linear fits of the normalized slice stresses over the linear part of the ramp: the points at
  // which the relaxation reached equilibrium. A point that hit the relaxation cap has grains on
  // the move (the surface's, or a creeping bulk): its stress is a snapshot of a transient.
  for (auto& p : R.ramp) p.fitted = !p.moving && p.converged;
  std::vector<double> A, B, zeros;
  for (int s = 0; s < sp.slices; ++s) {
    std::vector<double> x, y;
    for (const auto& p : R.ramp)
      if (p.fitted) {
        x.push_back(p.i);
        y.push_back(p.stress[std::size_t(s)].sigma_zz / R.sigma_bottom_0);
      }
    SliceFit f;
    f.slice = s;
    f.z_min = R.ramp.front().stress[std::size_t(s)].z_min;
    f.z_max = R.ramp.front().stress[std::size_t(s)].z_max;
    f.points_used = int(x.size());
    f.used = R.ramp.front().stress[std::size_t(s)].sigma_zz / R.sigma_bottom_0 >= 0.1;
    if (x.size() >= 2) {
      const double mx = mean(x), my = mean(y);
      double sxy = 0, sxx = 0;
      for (std::size_t k = 0; k < x.size(); ++k) {
        sxy += (x[k] - mx) * (y[k] - my);
        sxx += (x[k] - mx) * (x[k] - mx);
      }
      f.slope = sxy / sxx;
      f.intercept = my - f.slope * mx;
      f.zero_crossing = f.slope != 0 ? -f.intercept / f.slope : 0;
    }
    if (s == 0 && x.size() >= 2) R.i_c_terzaghi = f.zero_crossing;
    if (x.size() >= 2 && f.used) {
      A.push_back(f.intercept);
      B.push_back(f.slope);
      zeros.push_back(f.zero_crossing);
    }
    R.fits.push_back(f);
  }
  if (zeros.size() >= 2) {
    double y = 0;
    if (!line_intersection(A, B, R.i_c_intersection, y)) R.i_c_intersection = mean(zeros);
    // Spread: the pairwise intersections of the slice lines around the common point.
    std::vector<double> pair;
    for (std::size_t p = 0; p < A.size(); ++p)
      for (std::size_t q = p + 1; q < A.size(); ++q)
        if (std::abs(B[p] - B[q]) > 1e-12 * std::abs(B[p])) pair.push_back(-(A[p] - A[q]) / (B[p] - B[q]));
    R.i_c_intersection_spread = stdev(pair);
    R.i_c_zero_crossing = mean(zeros);
    R.i_c_zero_crossing_spread = stdev(zeros);
  }
  R.i_c_analytic = (sp.rho_s - sp.rho_w) * (1 - R.porosity_lattice) / sp.rho_w;
  R.i_c_analytic_geometric = (sp.rho_s - sp.rho_w) * (1 - R.porosity_geometric) / sp.rho_w;
  R.i_c_force_balance = R.i_ref * R.submerged_weight_sample / R.reference.total[2];
  R.i_c_assembly_balance = R.i_ref * W_total / R.reference.total[2];
  {
    const double d_max = *std::max_element(R.diameters.begin(), R.diameters.end());
    std::vector<double> fz(N);
    for (std::size_t k = 0; k < N; ++k) fz[k] = R.reference.force[k][2];
    R.bulk = bulk_band(R.positions, R.diameters, fz, R.area, d_max, R.grain_top - d_max, sp.rho_s, sp.rho_w, sp.g,
                       R.i_ref, R.i_c_intersection);
  }
  R.reynolds_at_analytic = R.reference.superficial_velocity * (R.i_c_analytic / R.i_ref) * d_sum / double(N) / sp.nu;
  add_stage(R, "detectors", sw);
  return R;
}

}  // namespace qs::coupling
