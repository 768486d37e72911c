#include "coupling/quick_condition.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numeric>

#include "core/error.hpp"
#include "dem/relax_progress.hpp"
#include "lbm/registry.hpp"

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
// A slice whose stress at rest is below this share of the bottom slice's is nearly empty (the
// loose top): its line is fitted, but left out of the intersection and the zero-crossing mean.
constexpr double kUsedSliceStress = 0.1;
// The free surface is sampled at d_min/32: its mean converges as the spacing squared away from
// the grains' rims, 1e-4 d_min.
constexpr double kSurfaceSpacing = 1.0 / 32;
// Stress samples over an averaging window once grains move.
constexpr long long kWindowSamples = 200;
// Grains whose expected force is below this share of their submerged weight times i are left out
// of the per-grain linearity deviation: a relative deviation of a force near zero says nothing.
constexpr double kLinearityFloor = 1e-3;
// The inertial solves' tau stays above this: TRT's stability at high lattice Reynolds numbers
// falls off as tau -> 1/2 (and the viscous relaxation in the pores slows as 1 / (tau - 1/2)).
constexpr double kMinInertialTau = 0.51;

void add_stage(QuickResult& r, const std::string& name, const Stopwatch& sw) {
  r.stages.push_back({name, sw.seconds(), peak_memory_mib()});
}

const char* sample_top_label(SampleTop t) {
  switch (t) {
    case SampleTop::bulk_equivalent: return "the uniform sample at the bulk porosity holding every grain";
    case SampleTop::mean_surface: return "mean free surface";
    case SampleTop::highest_grain: return "top of the highest grain";
  }
  return "";
}

// Geometric porosity of the band [z_lo, z_hi) (exact sphere-slab volumes); 1 for an empty band.
double band_porosity(const std::vector<geometry::Sphere>& spheres, double area, double z_lo, double z_hi) {
  if (!(z_hi > z_lo)) return 1;
  double solid = 0;
  for (const auto& s : spheres) solid += geometry::sphere_volume_in_slab(s, z_lo, z_hi);
  return 1 - solid / (area * (z_hi - z_lo));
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

SampleGeometry measure_sample(const std::vector<geometry::Sphere>& spheres, double lx, double ly, SampleTop top) {
  SampleGeometry G;
  G.area = lx * ly;
  double d_min = 1e300, d_max = 0, vol = 0;
  for (const auto& s : spheres) {
    const double d = 2 * s.radius;
    d_min = std::min(d_min, d);
    d_max = std::max(d_max, d);
    vol += M_PI * d * d * d / 6;
    G.grain_top = std::max(G.grain_top, s.centre[2] + s.radius);
  }
  const double H = G.grain_top;
  G.surface = geometry::surface_profile(spheres, lx, ly, kSurfaceSpacing * d_min);
  const auto [band_lo, band_hi] = bulk_band_limits(d_max, H);
  G.bulk_porosity = band_porosity(spheres, G.area, band_lo, band_hi);
  if (top == SampleTop::bulk_equivalent && !(G.bulk_porosity < 1))
    throw InputError(fmt::format("the sample ({:.4g} mm high) is too thin for a bulk band one d_max ({:.4g} mm) from "
                                 "the floor and from the top: sample.top = \"bulk_equivalent\" has no bulk porosity; "
                                 "use \"mean_surface\" or \"highest_grain\"",
                                 H * 1e3, d_max * 1e3));
  G.sample_length = top == SampleTop::bulk_equivalent ? vol / (G.area * (1 - G.bulk_porosity))
                    : top == SampleTop::mean_surface  ? G.surface.mean
                                                      : H;
  double solid_in = 0;
  for (const auto& s : spheres) solid_in += geometry::sphere_volume_in_slab(s, 0.0, G.sample_length);
  G.solid_above_sample = 1 - solid_in / vol;
  // The grains the sample counts: those inside [0, dL) for the mean surface, every one otherwise.
  G.solid_volume_sample = top == SampleTop::mean_surface ? solid_in : vol;
  G.porosity_geometric = 1 - G.solid_volume_sample / (G.area * G.sample_length);
  return G;
}

SliceDetectors fit_slices(const std::vector<RampPoint>& ramp, int slices, double sigma_bottom_0) {
  SliceDetectors D;
  std::vector<double> A, B, zeros;
  for (int s = 0; s < slices; ++s) {
    std::vector<double> x, y;
    for (const auto& p : ramp)
      if (p.fitted) {
        x.push_back(p.i);
        y.push_back(p.stress[std::size_t(s)].sigma_zz / sigma_bottom_0);
      }
    SliceFit f;
    f.slice = s;
    f.z_min = ramp.front().stress[std::size_t(s)].z_min;
    f.z_max = ramp.front().stress[std::size_t(s)].z_max;
    f.points_used = int(x.size());
    f.used = ramp.front().stress[std::size_t(s)].sigma_zz / sigma_bottom_0 >= kUsedSliceStress;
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
    if (s == 0 && x.size() >= 2) D.terzaghi = f.zero_crossing;
    if (x.size() >= 2 && f.used) {
      A.push_back(f.intercept);
      B.push_back(f.slope);
      zeros.push_back(f.zero_crossing);
    }
    D.fits.push_back(f);
  }
  if (zeros.size() >= 2) {
    double y = 0;
    if (!line_intersection(A, B, D.intersection, y)) D.intersection = mean(zeros);
    // Spread: the pairwise intersections of the slice lines around the common point.
    std::vector<double> pair;
    for (std::size_t p = 0; p < A.size(); ++p)
      for (std::size_t q = p + 1; q < A.size(); ++q)
        if (std::abs(B[p] - B[q]) > 1e-12 * std::abs(B[p])) pair.push_back(-(A[p] - A[q]) / (B[p] - B[q]));
    D.intersection_spread = stdev(pair);
    D.zero_crossing = mean(zeros);
    D.zero_crossing_spread = stdev(zeros);
  }
  return D;
}

namespace {

// The pressure gradient over the slab (FixedBed's drive) for a hydraulic gradient i over dL: the
// slab holds every grain, so the drop across it is dp = i gamma_w dL.
struct Drive {
  double gamma_w, to_slab;  // N/m^3; dL over the slab's length
  double gradient(double i) const { return i * gamma_w * to_slab; }
};

// The grains' sizes and submerged weights. Submerged weight: the lattice pressure is the excess
// over hydrostatic, so buoyancy is not in the LBM forces; it enters here, as (rho_s - rho_w) V g.
struct GrainSet {
  std::vector<double> d, submerged_weight;
  std::vector<Vec3> weight;  // the body force of each grain at i = 0
  double d_min = 1e300, d_max = 0, d_sum = 0, weight_total = 0;
  double d_sauter() const {  // sum d^3 / sum d^2
    double d2 = 0, d3 = 0;
    for (double x : d) {
      d2 += x * x;
      d3 += x * x * x;
    }
    return d3 / d2;
  }
};

GrainSet grain_set(const dem::Grains& g, const QuickSpec& sp) {
  GrainSet G;
  for (std::size_t k = 0; k < g.size(); ++k) {
    const double d = g.d[k];
    G.d_min = std::min(G.d_min, d);
    G.d_max = std::max(G.d_max, d);
    G.d_sum += d;
    G.d.push_back(d);
    G.submerged_weight.push_back((sp.rho_s - sp.fluid.density) * (M_PI * d * d * d / 6) * sp.gravity.g);
    G.weight.push_back(Vec3(0, 0, -G.submerged_weight.back()));
  }
  G.weight_total = std::accumulate(G.submerged_weight.begin(), G.submerged_weight.end(), 0.0);
  return G;
}

// Stage 1: the sample at rest under its submerged weight (i = 0); the DEM's reference state.
dem::RelaxResult settle_at_rest(dem::Simulation& sim, const GrainSet& gs, const dem::RelaxCriteria& relax, Progress& pr) {
  // The lattice pressure is the excess over hydrostatic: the grains feel gravity less buoyancy.
  sim.remove_force_contribution("gravity");
  sim.set_force_contribution("submerged_weight", gs.weight);
  dem::RelaxProgress rp(relax);
  const auto rel = sim.relax(relax, [&](long long steps, const dem::Equilibrium& e) {
    pr.tick("dem_rest", rp.status(steps, e), "  dem relax at i = 0: step {:>8}  unbalanced {:.2e}  kinetic {:.2e}", steps,
            e.unbalanced_force_ratio, e.kinetic_ratio);
  });
  pr.tick("dem_rest", rp.status(rel.steps, rel.final, true), "  dem relax at i = 0: step {:>8}  unbalanced {:.2e}  kinetic {:.2e}",
          rel.steps, rel.final.unbalanced_force_ratio, rel.final.kinetic_ratio);
  if (!rel.converged)
    Progress::warn("the sample did not reach equilibrium under its submerged weight in {} steps (unbalanced {:.2e})",
                   rel.steps, rel.final.unbalanced_force_ratio);
  sim.set_reference();
  return rel;
}

void report_sample(const SampleGeometry& G, SampleTop top, std::size_t grains, long long steps, Progress& pr) {
  pr.line("  sample at rest: {} grains, top of the highest at {:.4g} mm ({} DEM steps); free surface at {:.4g} mm "
          "(mean, rms roughness {:.3g} mm)",
          grains, G.grain_top * 1e3, steps, G.surface.mean * 1e3, G.surface.rms * 1e3);
  pr.line("  sample length dL = {:.4g} mm ({}): {:.2f} % of the grains' volume above it", G.sample_length * 1e3,
          sample_top_label(top), 100 * G.solid_above_sample);
  if (G.surface.open_fraction > 0 && top == SampleTop::mean_surface)
    Progress::warn("the free surface reaches the floor over {:.3g} % of the area (columns with no grain above them: "
                   "straight channels through the sample, as in a lattice-aligned array); the mean free surface counts "
                   "them at z = 0, so dL = {:.4g} mm is short of the sample: use sample.top = \"highest_grain\"",
                   100 * G.surface.open_fraction, G.sample_length * 1e3);
}

// Stage 2: the lattice, a slab [0, n_slab dx) holding every grain (dL <= n_slab dx) between fluid
// layers and Zou-He faces, and the fixed bed on it.
// tau: the collision's (0: the scene's lattice.tau).
FixedBed make_bed(const QuickSpec& sp, const std::vector<geometry::Sphere>& spheres, const BedLattice& lat, double tau = 0) {
  FixedBedSpec fb;
  fb.spheres = spheres;
  fb.grid = lat.grid;
  fb.slab_lo = lat.slab_lo;
  fb.slab_hi = lat.slab_hi;
  fb.schemes = sp.schemes;
  fb.params = sp.params;
  if (tau > 0) fb.params.tau = tau;
  fb.rho = sp.fluid.density;
  fb.nu = sp.fluid.kinematic_viscosity;
  fb.steady = sp.steady;
  if (!(fb.steady.velocity_tolerance > 0)) fb.steady.velocity_tolerance = 10 * fb.steady.tolerance;
  return FixedBed(std::move(fb));
}

// The lattice's porosity of the sample: its solid volume of the grains the sample counts, over
// A dL, as the geometric one; a warning where the two differ by more than the grains' random
// offsets allow.
double lattice_sample_porosity(const FixedBed& bed, const BedLattice& lat, const SampleGeometry& G, SampleTop top,
                               double d_min, Progress& pr) {
  const double slab_length = (lat.slab_hi - lat.slab_lo) * lat.grid.dx;
  const double n = top == SampleTop::mean_surface
                       ? bed.lattice_porosity(0.0, G.sample_length)
                       : 1 - (1 - bed.lattice_porosity(0.0, slab_length)) * slab_length / G.sample_length;
  // A sphere's nodes miss or add at most a half-node shell, 3 (1 - n) / N of the porosity at N nodes
  // per diameter; grains at random offsets cancel that to far below a tenth of it, grains aligned
  // with the lattice (a cubic array on the nodes) do not.
  const double n_nodes = d_min / lat.grid.dx;
  const double bound = kPorosityShellShare * 3 * (1 - G.porosity_geometric) / n_nodes;
  if (std::abs(n - G.porosity_geometric) > bound)
    Progress::warn("the lattice porosity {:.4f} differs from the geometric {:.4f} by more than {:.3g} (a tenth of "
                   "the half-node shell at {:.1f} nodes per d_min): grains aligned with the lattice or under-resolved; "
                   "the classical i_c of the two differ by {:.2g} %: raise lattice.nodes_per_d_min or offset the grains",
                   n, G.porosity_geometric, bound, n_nodes, 100 * std::abs(G.porosity_geometric - n) / (1 - G.porosity_geometric));
  pr.line("  lattice {} x {} x {} ({} fluid nodes), dx = {:.4g} m ({:.1f} nodes per d_min), slab {:.4g} mm; "
          "sample porosity {:.4f} (lattice) {:.4f} (geometric)",
          lat.grid.nx, lat.grid.ny, lat.grid.nz, bed.topology().size(), lat.grid.dx, n_nodes, slab_length * 1e3, n,
          G.porosity_geometric);
  return n;
}

// The reference gradient. The lattice is weakly compressible: the drive builds lattice density
// differences up to about 3 G_lu n_slab, and the physical gradients (i ~ 1) would make them O(1)
// at tau ~ 1. Stokes flow is linear, so the reference is solved at a gradient small enough for
// that bound to be `reference_density_variation`, and the ramp scales it. Below tau = 1 the
// velocity of a given G_lu grows as 1/nu_lu, and with it the lattice Reynolds number u d / nu_lu
// as 1/nu_lu^2 (x100 at tau = 0.55): the drive shrinks by nu_lu^2 there, so that the reference
// flow is as close to Stokes flow as at tau = 1 (and the ramp's linear scaling as exact) whatever
// tau is chosen for convergence.
double reference_gradient(const QuickSpec& sp, const FixedBed& bed, int n_slab, const Drive& drive) {
  if (sp.gradient.reference > 0) return sp.gradient.reference;
  const double nu_ratio = std::min(1.0, bed.units().nu_lu() / (0.5 / 3.0));
  return bed.units().force_density_to_si(sp.reference_density_variation * nu_ratio * nu_ratio / (3.0 * n_slab)) /
         (drive.gamma_w * drive.to_slab);
}

// Stage 3: the seepage forces at the reference gradient.
FixedBedSolution solve_reference(FixedBed& bed, const QuickSpec& sp, double i_ref, const Drive& drive, double area,
                                 Progress& pr) {
  pr.line("  lbm at the reference gradient i = {:.4g}", i_ref);
  FixedBedSolution ref = bed.solve(drive.gradient(i_ref), pr, sp.reference_hooks, "lbm_reference");
  if (!ref.converged)
    Progress::warn("the reference flow did not converge in {} steps (residual {:.2e}); raise flow.max_steps", ref.steps,
                   ref.residual);
  pr.line("    {} steps, {:.1f} s, sum Fz / (dp A) = {:.6f}, max|u| = {:.2e} lu, rho in [{:.6f}, {:.6f}]; distance to the "
          "steady state {:.1e} (extrapolated, decay {:.3f} per {}-step window)",
          ref.steps, ref.wall_time_s, ref.total[2] / (ref.pressure_drop * area), ref.u_max_lu, ref.rho_min, ref.rho_max,
          ref.error_estimate, ref.decay_rate, ref.window);
  return ref;
}

// Stage 3b: the proportionality check, solves at multiples of the reference gradient.
struct Linearity {
  std::vector<LinearityCheck> checks;
  double total = 0, per_grain = 0;  // the worst deviations over the checks
};

// The grains' heights at rest and the slices, for the slice loads of a check.
struct SliceGrains {
  std::vector<double> z;
  double sample_length = 0;
  int slices = 1;
};

// The worst relative error of a slice's seepage load: over the slice bottoms z_s = s dL / n, the
// z force on the grains whose centres lie above it, against the scaled reference's. Each slice's
// zero crossing moves by about this fraction; the bottom's load is the whole bed's, G V by the
// momentum balance whatever the flow, so it does not move.
double slice_load_deviation(const FixedBedSolution& s, const FixedBedSolution& ref, double scale, const SliceGrains& sg) {
  double worst = 0;
  for (int b = 1; b < sg.slices; ++b) {
    const double z = sg.sample_length * b / sg.slices;
    double got = 0, expect = 0;
    for (std::size_t k = 0; k < sg.z.size(); ++k)
      if (sg.z[k] >= z) {
        got += s.force[k][2];
        expect += scale * ref.force[k][2];
      }
    if (expect > 0) worst = std::max(worst, std::abs(got - expect) / expect);
  }
  return worst;
}

LinearityCheck linearity_at(double i, const FixedBedSolution& s, const FixedBedSolution& ref, double i_ref,
                            const GrainSet& gs, const SliceGrains& sg, double nu, Progress& pr) {
  const std::size_t N = gs.d.size();
  LinearityCheck c;
  c.i = i;
  c.steps = s.steps;
  c.converged = s.converged;
  c.error_estimate = s.error_estimate;
  const double scale = i / i_ref;
  c.total_ratio = s.total[2] / (scale * ref.total[2]);
  std::size_t worst = 0;
  for (std::size_t k = 0; k < N; ++k) {
    const double dev = std::abs(s.force[k][2] - scale * ref.force[k][2]) / gs.submerged_weight[k];
    if (dev > c.max_grain_deviation) {
      c.max_grain_deviation = dev;
      worst = k;
    }
  }
  pr.line("    worst grain {}: Fz {:.4e} N vs {:.4e} N scaled from the reference (W' = {:.4e} N)", worst, s.force[worst][2],
          scale * ref.force[worst][2], gs.submerged_weight[worst]);
  c.reynolds = s.superficial_velocity * gs.d_sum / double(N) / nu;
  // per grain: relative to the grain's own expected force (force over weight at gradient i)
  for (std::size_t k = 0; k < N; ++k) {
    const double expect = scale * ref.force[k][2];
    if (std::abs(expect) > kLinearityFloor * gs.submerged_weight[k] * i)
      c.per_grain = std::max(c.per_grain, std::abs(s.force[k][2] - expect) / std::abs(expect));
  }
  c.mach = s.u_max_lu * std::sqrt(3.0);
  c.slice_load = slice_load_deviation(s, ref, scale, sg);
  pr.line("    total ratio {:.6f}, max per-grain deviation {:.2e} W', slice loads {:.2e}, Re = {:.3g}, Ma = {:.3g}",
          c.total_ratio, c.max_grain_deviation, c.slice_load, c.reynolds, c.mach);
  return c;
}

Linearity check_linearity(FixedBed& bed, const QuickSpec& sp, const FixedBedSolution& ref, double i_ref,
                          const Drive& drive, const GrainSet& gs, const SliceGrains& sg, Progress& pr) {
  Linearity L;
  for (double factor : sp.gradient.linearity) {
    const double i = factor * i_ref;
    pr.line("  lbm linearity check at i = {:.4g} ({:g} x reference)", i, factor);
    const auto s = bed.solve(drive.gradient(i), pr, {}, fmt::format("lbm_linearity_{:g}x", factor));
    L.checks.push_back(linearity_at(i, s, ref, i_ref, gs, sg, sp.fluid.kinematic_viscosity, pr));
    L.total = std::max(L.total, std::abs(L.checks.back().total_ratio - 1));
    L.per_grain = std::max(L.per_grain, L.checks.back().per_grain);
  }
  return L;
}

// Stage 3c (flow.regime = "inertial"): solves at physical gradients, fractions of the classical
// i_c, on a bed whose tau puts the peak lattice Mach number of the largest at flow.inertial_mach
// (the reference's peak velocity scaled to it: inertia only lowers it). The ramp interpolates each
// grain's departure from the scaled reference between them (InertialForces).
struct Inertial {
  std::vector<LinearityCheck> checks;
  InertialForces forces;
  double tau = 0;
  double interpolation_error = std::numeric_limits<double>::quiet_NaN();
  bool own_reference = false;  // the departures are from a creeping-flow solve on the inertial bed
};

// Each interior solve predicted from the others: the worst |F_k - predicted| / W'_k.
double interpolation_error(const std::vector<double>& i, const std::vector<std::vector<Vec3>>& F, const FixedBedSolution& ref,
                           double i_ref, const GrainSet& gs) {
  double worst = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t left = 0; left + 1 < i.size(); ++left) {
    InertialForces without(ref.force, i_ref);
    for (std::size_t m = 0; m < i.size(); ++m)
      if (m != left) without.add(i[m], F[m]);
    const auto pred = without.at(i[left]);
    double e = 0;
    for (std::size_t k = 0; k < pred.size(); ++k) e = std::max(e, (pred[k] - F[left][k]).norm() / gs.submerged_weight[k]);
    worst = std::isnan(worst) ? e : std::max(worst, e);
  }
  return worst;
}

Inertial solve_inertial(const QuickSpec& sp, const std::vector<geometry::Sphere>& spheres, const BedLattice& lat,
                        const FixedBed& ref_bed, const FixedBedSolution& ref, double i_ref, double i_c, const Drive& drive,
                        const GrainSet& gs, const SliceGrains& sg, Progress& pr) {
  Inertial I;
  const double i_top = sp.regime.gradients.back() * i_c;
  const double u_peak = ref_bed.units().velocity_to_si(ref.u_max_lu) * i_top / i_ref;
  I.tau = std::min(sp.params.tau, Units::tau_for_mach(u_peak, lat.grid.dx, sp.fluid.kinematic_viscosity, sp.regime.mach));
  if (I.tau < kMinInertialTau) {
    Progress::warn("the inertial solves need tau = {:.4f} for a peak Mach number of {:g} at i = {:.3g}; run at tau = {:g} "
                   "(Mach {:.2g}): raise lattice.nodes_per_d_min or lower flow.inertial_gradients",
                   I.tau, sp.regime.mach, i_top, kMinInertialTau, sp.regime.mach * (kMinInertialTau - 0.5) / (I.tau - 0.5));
    I.tau = kMinInertialTau;
  }
  const double need = 2.0 * double(ref_bed.memory_bytes());
  if (sp.memory_limit_bytes > 0 && need > sp.memory_limit_bytes)
    throw InputError(fmt::format("the inertial path needs a second lattice beside the reference's, {:.2f} GiB in all, more than "
                                 "the {:.2f} GiB this run may use: set flow.regime = \"stokes\", lower lattice.nodes_per_d_min, "
                                 "or raise --max-memory",
                                 need / 1073741824.0, sp.memory_limit_bytes / 1073741824.0));
  FixedBed bed = make_bed(sp, spheres, lat, I.tau);
  // Where the steady state moves with tau (Bouzidi's does: docs/measurement-log.md), the departures
  // are taken from a creeping-flow solve on this bed, so that they hold the inertia alone and not
  // the change of tau.
  const bool tau_free = lbm::scheme_info("collision", sp.schemes.collision).tau_free_steady &&
                        lbm::scheme_info("solid_boundary", sp.schemes.solid).tau_free_steady;
  if (!lbm::scheme_info("solid_boundary", sp.schemes.solid).conserves_mass)
    Progress::warn("the inertial path's departures with {}, whose links leak mass, hold more than inertia: several times "
                   "halfway bounce-back's on the same packing and gradient (docs/measurement-log.md, Beyond creeping flow)",
                   sp.schemes.solid);
  FixedBedSolution own;
  if (!tau_free && I.tau != sp.params.tau) {
    pr.line("  lbm inertial creeping-flow reference at i = {:.4g}, tau = {:.4g} (the steady state of {} moves with tau)", i_ref,
            I.tau, sp.schemes.solid);
    own = bed.solve(drive.gradient(i_ref), pr, {}, "lbm_inertial_reference");
    I.own_reference = true;
  }
  const FixedBedSolution& base = I.own_reference ? own : ref;
  I.forces = InertialForces(base.force, i_ref);
  std::vector<double> gradients;
  std::vector<std::vector<Vec3>> forces;
  for (double f : sp.regime.gradients) {
    const double i = f * i_c;
    pr.line("  lbm inertial solve at i = {:.4g} ({:g} x the classical i_c), tau = {:.4g}", i, f, I.tau);
    const auto sol = bed.solve(drive.gradient(i), pr, {}, fmt::format("lbm_inertial_{:g}", f));
    if (!sol.converged)
      Progress::warn("the inertial solve at i = {:.4g} did not converge in {} steps; raise flow.max_steps", i, sol.steps);
    I.checks.push_back(linearity_at(i, sol, base, i_ref, gs, sg, sp.fluid.kinematic_viscosity, pr));
    I.forces.add(i, sol.force);
    gradients.push_back(i);
    forces.push_back(sol.force);
  }
  I.interpolation_error = interpolation_error(gradients, forces, base, i_ref, gs);
  return I;
}

// Stage 4: one gradient of the ramp on a DEM state: relax; static if no more than bulk_fraction of
// the grains moved beyond the threshold, else the stresses averaged over a window.
class Ramp {
 public:
  Ramp(const QuickSpec& sp, FixedBed& bed, const FixedBedSolution& ref, double i_ref, const InertialForces& inertial,
       const Drive& drive, const GrainSet& gs, double sample_length, Progress& pr)
      : sp_(sp), bed_(bed), ref_(ref), i_ref_(i_ref), inertial_(inertial), drive_(drive), gs_(gs), dL_(sample_length),
        pr_(pr), threshold_(sp.onset.motion_threshold * gs.d_min) {}

  RampPoint evaluate(dem::Simulation& s, double i) const {
    RampPoint p;
    p.i = i;
    // The seepage forces at gradient i: the reference's scaled by i/i_ref, interpolated between the
    // inertial solves, or a solve at i.
    const bool solve = sp_.gradient.recompute_forces && i > 0, interpolate = !solve && !inertial_.empty();
    std::vector<Vec3> seepage = solve ? solved_seepage(i) : interpolate ? inertial_.at(i) : ref_.force;
    const double scale = solve || interpolate ? 1.0 : i / i_ref_;
    std::vector<Vec3> f(seepage.size());  // the grains' whole non-contact force, as the DEM sums it
    for (std::size_t k = 0; k < f.size(); ++k) {
      f[k] = gs_.weight[k] + scale * seepage[k];
      p.total_force_z += f[k][2] - gs_.weight[k][2];
    }
    s.set_force_contribution("seepage", std::move(seepage), scale);
    relax(s, p);
    p.max_displacement = s.max_displacement();
    p.lifted_fraction = lifted(s);
    p.moving = p.lifted_fraction > sp_.onset.bulk_fraction;
    if (!p.moving) p.stress = s.stress_profile(sp_.slices.count, 0.0, dL_);
    else average_window(s, p);
    if (sp_.keep_ramp_grains) keep_grains(s, f, p);
    return p;
  }

 private:
  // The seepage forces of a flow solved at gradient i (QuickSpec::recompute_forces).
  std::vector<Vec3> solved_seepage(double i) const {
    return bed_.solve(drive_.gradient(i), pr_, {}, fmt::format("lbm_ramp_i{:.4g}", i)).force;
  }
  double lifted(const dem::Simulation& s) const {
    std::size_t n = 0;
    for (const auto& d : s.displacement()) n += d.norm() > threshold_;
    return double(n) / double(gs_.d.size());
  }
  // Relax in windows; stop early once the bulk has moved (it will not settle: the frozen seepage
  // forces exceed the weight).
  void relax(dem::Simulation& s, RampPoint& p) const {
    const long long every = std::max<long long>(1, sp_.relax.check_every);
    const long long cap = std::min<long long>(sp_.relax.max_steps, sp_.onset.max_relax_steps);
    while (p.dem_steps < cap) {
      s.run(every);
      p.dem_steps += every;
      if (lifted(s) > sp_.onset.bulk_fraction) break;
      const auto e = s.equilibrium();
      if (e.unbalanced_force_ratio < sp_.relax.unbalanced_force_ratio && e.kinetic_ratio < sp_.relax.kinetic_ratio) {
        p.converged = true;
        break;
      }
    }
  }
  void average_window(dem::Simulation& s, RampPoint& p) const {
    std::vector<std::vector<dem::SliceStress>> samples;
    s.run(sp_.onset.window_steps, [&](const dem::Simulation& ss) { samples.push_back(ss.stress_profile(sp_.slices.count, 0.0, dL_)); },
          std::max<long long>(1, sp_.onset.window_steps / kWindowSamples));
    p.dem_steps += sp_.onset.window_steps;
    p.max_displacement = s.max_displacement();
    p.stress = average(samples);
  }
  void keep_grains(const dem::Simulation& s, const std::vector<Vec3>& f, RampPoint& p) const {
    p.grains.positions = s.wrapped_positions();
    p.grains.displacement = s.displacement();
    for (std::size_t k = 0; k < f.size(); ++k) {
      p.grains.force.push_back(f[k] - gs_.weight[k]);
      const double z = p.grains.positions[k][2];
      double szz = 0;
      for (const auto& sl : p.stress)
        if (z >= sl.z_min && z < sl.z_max) szz = sl.sigma_zz;
      p.grains.sigma_zz.push_back(szz);
    }
  }

  const QuickSpec& sp_;
  FixedBed& bed_;
  const FixedBedSolution& ref_;
  double i_ref_;
  const InertialForces& inertial_;
  const Drive& drive_;
  const GrainSet& gs_;
  double dL_;
  Progress& pr_;
  double threshold_;  // m, the displacement that counts as motion
};

// The ramp's gradients in order; the last static state and gradient, and the first moving one.
struct RampSweep {
  std::vector<RampPoint> points;
  std::optional<dem::Simulation> last_static;
  double i_static = 0, i_moving = -1;
  double i_first_grain_motion = NAN;
};

RampSweep sweep_ramp(const Ramp& ramp, dem::Simulation& sim, const QuickSpec& sp, double d_min, Progress& pr) {
  RampSweep R;
  R.last_static = sim;
  for (int k = 0; k < sp.gradient.steps; ++k) {
    const double i = sp.gradient.steps > 1 ? sp.gradient.max * k / (sp.gradient.steps - 1) : 0.0;
    RampPoint p = ramp.evaluate(sim, i);
    pr.step("ramp",
            {k + 1, double(k + 1) / sp.gradient.steps, double(sp.gradient.steps - k - 1), fmt::format("i = {:g} in {} gradients", sp.gradient.max, sp.gradient.steps),
             {{"i", i}, {"moving", p.moving ? 1.0 : 0.0}, {"lifted_fraction", p.lifted_fraction},
              {"max_displacement_d_min", p.max_displacement / d_min}, {"dem_steps", double(p.dem_steps)},
              {"sigma_zz_bottom", p.stress.front().sigma_zz}}},
            "  i = {:6.3f}: {}  moved {:5.1f}% of grains, max displacement {:.2e} d_min, {} DEM steps, bottom sigma_zz {:.4g} Pa",
            i, p.moving ? "MOVING" : (p.converged ? "static" : "static (relax cap)"), 100 * p.lifted_fraction,
            p.max_displacement / d_min, p.dem_steps, p.stress.front().sigma_zz);
    if (p.lifted_fraction > 0 && std::isnan(R.i_first_grain_motion)) R.i_first_grain_motion = i;
    if (!p.moving) {
      R.last_static = sim;
      R.i_static = i;
    } else if (R.i_moving < 0) {
      R.i_moving = i;
    }
    R.points.push_back(std::move(p));
  }
  return R;
}

// Stage 5a: the motion onset, refined by bisection between the last static and the first moving
// gradient; {NaN, NaN} when the ramp never moved the bulk.
std::pair<double, double> bisect_onset(const Ramp& ramp, RampSweep& sweep, int steps, Progress& pr) {
  if (!(sweep.i_moving > 0)) return {NAN, NAN};
  double lo = sweep.i_static, hi = sweep.i_moving;
  for (int it = 0; it < steps; ++it) {
    const double mid = 0.5 * (lo + hi);
    dem::Simulation trial = *sweep.last_static;
    RampPoint p = ramp.evaluate(trial, mid);
    pr.step("onset_bisection",
            {it + 1, double(it + 1) / steps, double(steps - it - 1), fmt::format("{} bisections", steps),
             {{"i", mid}, {"moving", p.moving ? 1.0 : 0.0}}},
            "  onset bisection i = {:.4f}: {}", mid, p.moving ? "moving" : "static");
    if (p.moving) hi = mid;
    else {
      lo = mid;
      sweep.last_static = std::move(trial);
    }
  }
  return {lo, hi};
}

// Stage 5: the detectors over the ramp, and the classical values and balances they are read
// against.
void detect(QuickResult& R, RampSweep sweep, const Ramp& ramp, const QuickSpec& sp, const GrainSet& gs, Progress& pr) {
  R.ramp = std::move(sweep.points);
  R.sigma_bottom_0 = R.ramp.front().stress.front().sigma_zz;
  if (!(R.sigma_bottom_0 > 0)) throw std::runtime_error("no compressive stress at the bottom of the sample at i = 0");
  const auto [lo, hi] = bisect_onset(ramp, sweep, sp.onset.bisection_steps, pr);
  R.i_c_motion_bracket_lo = lo;
  R.i_c_motion_bracket_hi = hi;
  R.i_c_motion = 0.5 * (lo + hi);
  if (std::isnan(lo))
    Progress::warn("no bulk motion up to the ramp's last gradient i = {:g} (more than {:g} % of the grains moving): "
                   "critical_gradient_motion is null; raise gradient.max (the classical i_c of this sample is {:.3g})",
                   sp.gradient.max, 100 * sp.onset.bulk_fraction, (sp.rho_s - sp.fluid.density) * (1 - R.porosity_geometric) / sp.fluid.density);
  // Linear fits of the normalized slice stresses over the linear part of the ramp: the points at
  // which the relaxation reached equilibrium. A point that hit the relaxation cap has grains on
  // the move (the surface's, or a creeping bulk): its stress is a snapshot of a transient.
  for (auto& p : R.ramp) p.fitted = !p.moving && p.converged;
  SliceDetectors D = fit_slices(R.ramp, sp.slices.count, R.sigma_bottom_0);
  R.fits = std::move(D.fits);
  R.i_c_intersection = D.intersection;
  R.i_c_intersection_spread = D.intersection_spread;
  R.i_c_zero_crossing = D.zero_crossing;
  R.i_c_zero_crossing_spread = D.zero_crossing_spread;
  R.i_c_terzaghi = D.terzaghi;
  R.i_c_analytic = (sp.rho_s - sp.fluid.density) * (1 - R.porosity_lattice) / sp.fluid.density;
  R.i_c_analytic_geometric = (sp.rho_s - sp.fluid.density) * (1 - R.porosity_geometric) / sp.fluid.density;
  R.i_c_force_balance = R.i_ref * R.submerged_weight_sample / R.reference.total[2];
  R.i_c_assembly_balance = R.i_ref * gs.weight_total / R.reference.total[2];
  const std::size_t N = gs.d.size();
  std::vector<double> fz(N);
  for (std::size_t k = 0; k < N; ++k) fz[k] = R.reference.force[k][2];
  const auto [band_lo, band_hi] = bulk_band_limits(gs.d_max, R.grain_top);
  R.bulk = bulk_band(R.positions, R.diameters, fz, R.area, band_lo, band_hi, sp.rho_s, sp.fluid.density, sp.gravity.g, R.i_ref,
                     R.i_c_intersection);
  R.reynolds_at_analytic = R.reference.superficial_velocity * (R.i_c_analytic / R.i_ref) * gs.d_sum / double(N) / sp.fluid.kinematic_viscosity;
}

}  // namespace

// measure_sample's figures in the result.
void keep_sample(QuickResult& R, const SampleGeometry& G, const QuickSpec& sp) {
  R.area = G.area;
  R.grain_top = G.grain_top;
  R.surface = G.surface;
  R.bulk_porosity = G.bulk_porosity;
  R.sample_length = G.sample_length;
  R.solid_above_sample = G.solid_above_sample;
  R.porosity_geometric = G.porosity_geometric;
  R.submerged_weight_sample = (sp.rho_s - sp.fluid.density) * sp.gravity.g * G.solid_volume_sample;
}

// The regime (flow.regime), chosen before any solve from the Reynolds number Kozeny-Carman
// predicts at the sample's classical i_c.
RegimeChoice sample_regime(const QuickSpec& sp, const SampleGeometry& G, const GrainSet& gs, double i_c, Progress& pr) {
  const double re = kozeny_reynolds(G.porosity_geometric, gs.d_sauter(), gs.d_sum / double(gs.d.size()), i_c, sp.gravity.g,
                                    sp.fluid.kinematic_viscosity);
  RegimeChoice c = choose_regime(sp.regime.regime, re);
  pr.line("  flow regime: {} ({})", c.ran, c.why);
  return c;
}

QuickResult run_quick_condition(QuickSpec sp, Progress& pr) {
  QuickResult R;
  const GrainSet gs = grain_set(sp.grains, sp);
  const std::size_t N = gs.d.size();
  R.diameters = gs.d;
  R.submerged_weight = gs.submerged_weight;

  // ---- 1. the sample at rest, and where it ends
  Stopwatch sw;
  dem::Simulation sim(std::move(sp.grains), sp.box, sp.law, sp.dem_options);
  const auto rest = settle_at_rest(sim, gs, sp.relax, pr);
  R.rest_converged = rest.converged;
  R.positions = sim.wrapped_positions();
  std::vector<geometry::Sphere> spheres;
  for (std::size_t k = 0; k < N; ++k) spheres.push_back({R.positions[k], R.diameters[k] / 2});
  const SampleGeometry G = measure_sample(spheres, sp.box.lx, sp.box.ly, sp.sample_top);
  keep_sample(R, G, sp);
  add_stage(R, "dem_rest", sw);
  report_sample(G, sp.sample_top, N, rest.steps, pr);
  const double i_c_sample = (sp.rho_s - sp.fluid.density) * (1 - G.porosity_geometric) / sp.fluid.density;
  R.regime = sample_regime(sp, G, gs, i_c_sample, pr);

  // ---- 2. the lattice. The drive (a body force over the slab, which holds every grain) is set so
  // that the drop across the slab is dp = i gamma_w dL: FixedBed's gradient is dp over the slab.
  sw = Stopwatch();
  const BedLattice lat = bed_lattice(sp.box.lx, sp.box.ly, gs.d_min, R.grain_top, sp.nodes_per_d_min, sp.buffer_nodes);
  const int n_slab = lat.slab_hi - lat.slab_lo;
  const Drive drive{sp.fluid.density * sp.gravity.g, R.sample_length / (n_slab * lat.grid.dx)};
  FixedBed bed = make_bed(sp, spheres, lat);
  R.units = bed.units();
  R.porosity_lattice = lattice_sample_porosity(bed, lat, G, sp.sample_top, gs.d_min, pr);
  add_stage(R, "lattice", sw);

  // ---- 3. seepage forces at the reference gradient, and the proportionality check
  sw = Stopwatch();
  R.i_ref = reference_gradient(sp, bed, n_slab, drive);
  R.reference = solve_reference(bed, sp, R.i_ref, drive, R.area, pr);
  if (sp.keep_fields) R.reference_fields = bed.fields();
  add_stage(R, "lbm_reference", sw);
  sw = Stopwatch();
  SliceGrains sg{{}, R.sample_length, sp.slices.count};
  for (const auto& x : R.positions) sg.z.push_back(x[2]);
  Linearity lin = check_linearity(bed, sp, R.reference, R.i_ref, drive, gs, sg, pr);
  R.linearity = std::move(lin.checks);
  R.linearity_deviation_total = lin.total;
  R.linearity_deviation_per_grain = lin.per_grain;
  add_stage(R, "lbm_linearity", sw);
  Inertial inertial;
  if (R.regime.ran == "inertial") {
    sw = Stopwatch();
    inertial = solve_inertial(sp, spheres, lat, bed, R.reference, R.i_ref, i_c_sample, drive, gs, sg, pr);
    R.inertial = inertial.checks;
    R.inertial_tau = inertial.tau;
    R.inertial_own_reference = inertial.own_reference;
    R.inertial_interpolation_error = inertial.interpolation_error;
    add_stage(R, "lbm_inertial", sw);
  }

  // ---- 4. the ramp
  sw = Stopwatch();
  const Ramp ramp(sp, bed, R.reference, R.i_ref, inertial.forces, drive, gs, R.sample_length, pr);
  RampSweep sweep = sweep_ramp(ramp, sim, sp, gs.d_min, pr);
  R.i_first_grain_motion = sweep.i_first_grain_motion;
  add_stage(R, "dem_ramp", sw);

  // ---- 5. detectors
  sw = Stopwatch();
  detect(R, std::move(sweep), ramp, sp, gs, pr);
  add_stage(R, "detectors", sw);
  return R;
}

}  // namespace qs::coupling
