#pragma once
// The quick condition, end to end (the paper's section 4): a packing at rest, the seepage forces
// on the fixed grains from the LBM at a reference gradient (checked for proportionality at other
// gradients), then the DEM under submerged weight plus the scaled forces at each gradient of the
// ramp, the slice stresses, and the critical gradient from three detectors.
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/constants.hpp"
#include "core/progress.hpp"
#include "core/types.hpp"
#include "coupling/fixed_bed.hpp"
#include "coupling/inertia.hpp"
#include "dem/simulation.hpp"
#include "geometry/surface.hpp"
#include "lbm/solver.hpp"
#include "lbm/steady.hpp"
#include "scene/quick_scene.hpp"

namespace qs::coupling {

// Where the sample ends (its length dL from the floor, the length of the hydraulic gradient
// i = dp / (gamma_w dL) and of the porosity in Terzaghi's i_c = (rho_s - rho_w)(1 - n)/rho_w).
// The classical i_c is that of a uniform sample; a deposited one is not (a loose floor layer, a
// rough top whose grains stand out by up to a diameter).
//   bulk_equivalent (every scene): dL = V_grains / (A (1 - n_bulk)), the uniform sample at the
//     bulk band's porosity (BulkBand's band: one d_max above the floor to one d_max below the top
//     of the highest grain) that holds every grain: the Gibbs dividing surface of the solid
//     fraction profile. The sample's porosity, 1 - V_grains/(A dL), is then the bulk's, and its
//     whole submerged weight is in the balance, so the classical i_c is both the bulk's and the
//     whole assembly's. Neither alternative has both: the mean free surface leaves the grains
//     above it out, the top of the highest grain puts the loose top layer into n.
//   mean_surface: dL = the mean height of the free surface (geometry::surface_profile), as a lab
//     measures a sample with a rough top; the porosity is that of [0, dL), grains sticking out
//     above it are outside the sample.
//   highest_grain: dL = the top of the highest grain, every grain inside the sample; the porosity
//     includes the loose top.
enum class SampleTop { bulk_equivalent, mean_surface, highest_grain };

// The reference solve's options from the scene's [flow] solve: it stops when the extrapolated
// distance to the steady state of the total force and of every grain's force is below the
// tolerance, and of the flux below 10x that (the flux only enters the Reynolds number and the
// permeability it reports) (lbm/steady.hpp; issue 14).
inline lbm::SteadyOptions quick_steady_options(const scene::RunSpec& flow = scene::kQuickFlow) {
  lbm::SteadyOptions o;
  o.rule = lbm::StopRule::extrapolated;
  o.max_steps = flow.max_steps;
  o.tolerance = flow.tolerance;
  o.check_every = flow.check_every;
  o.extrapolation_order = flow.extrapolation;
  return o;
}

struct QuickSpec {
  // The scene's sections the pipeline reads as they are (scene/quick_scene.hpp holds their one
  // set of defaults)...
  scene::FluidSpec fluid;
  scene::GravitySpec gravity;
  scene::SlicesSpec slices;
  scene::GradientSpec gradient;
  scene::RegimeSpec regime;
  scene::OnsetSpec onset;
  // ... and those it reads in dem's and lbm's types (app/run_quick.cpp: quick_spec): no defaults here
  dem::Grains grains;  // at rest on the floor (deposited, or read from a file)
  dem::Box box;
  dem::ContactLaw law;
  dem::SimulationOptions dem_options;
  dem::RelaxCriteria relax;           // per gradient
  double rho_s = 0;                   // grains.density, kg/m^3
  SampleTop sample_top = SampleTop::bulk_equivalent;  // sample.top
  double nodes_per_d_min = 0;         // lattice.nodes_per_d_min
  int buffer_nodes = 0;               // flow.buffer_nodes: fluid layers below the floor and above the top grain
  lbm::SchemeChoice schemes;
  lbm::CollisionParams params;
  lbm::SteadyOptions steady = quick_steady_options();
  lbm::SteadyHooks reference_hooks;  // checkpoints of the reference solve, or one to resume from
  // Automatic reference gradient (gradient.reference = 0): 3 G_lu n_slab (the largest lattice
  // density change the drive can build) equals this, times (nu_lu / nu_lu(tau = 1))^2 below
  // tau = 1: the lattice Reynolds and Mach numbers of tau = 1, not above
  double reference_density_variation = 2e-3;
  // The memory the run may use (bytes, 0: no limit): the inertial path's second lattice is
  // refused before it is allocated where the two would not fit.
  double memory_limit_bytes = 0;
  // What app/ asks to be kept for its ParaView files: the reference solve's lattice fields
  // (QuickResult::reference_fields) and, per ramp gradient, the grains (RampPoint::grains).
  bool keep_fields = false;
  bool keep_ramp_grains = false;
};

struct SliceFit {
  int slice = 0;
  double z_min = 0, z_max = 0;
  double slope = 0, intercept = 0, zero_crossing = 0;
  int points_used = 0;
  bool used = true;  // in the detectors: slices nearly empty at rest (normalized stress < 0.1) are not
};

struct RampPoint {
  double i = 0;
  bool moving = false;       // the bulk moved: more than bulk_fraction of the grains beyond the threshold
  double lifted_fraction = 0;  // fraction of grains displaced beyond the threshold
  bool converged = false;    // the relaxation met its criteria
  bool fitted = false;       // in the slice fits: static and converged (the linear part)
  double max_displacement = 0;  // m, since i = 0
  long long dem_steps = 0;
  std::vector<dem::SliceStress> stress;  // time-averaged when moving
  double total_force_z = 0;  // N, hydrodynamic, sum over grains
  // QuickSpec::keep_ramp_grains only: the grains at the end of this gradient (wrapped centres),
  // their hydrodynamic forces (N), and the sigma_zz (Pa) of the slice holding each centre (0 for
  // a grain above the sample, z >= dL, where no slice is).
  struct Grains {
    std::vector<Vec3> positions, force, displacement;  // displacement: m, since i = 0 (unwrapped)
    std::vector<double> sigma_zz;
  } grains;
};

struct LinearityCheck {
  double i = 0;
  double total_ratio = 0;        // sum F_z(i) / ((i/i_ref) sum F_z(i_ref))
  double max_grain_deviation = 0;  // max |F_z,k(i) - (i/i_ref) F_z,k(i_ref)| / W'_k over grains
  double reynolds = 0;
  long steps = 0;
  bool converged = false;        // the solve met its stop rule
  double error_estimate = 0;     // the solve's extrapolated distance to its steady state
  double per_grain = 0;          // max |F_z,k(i) - expected| / |expected| over grains with a force above the floor
  double mach = 0;               // peak lattice Mach number of the solve
  // the worst relative error of a slice's seepage load (the force on the grains above its
  // bottom) against the scaled reference: each slice's zero crossing moves by about this
  double slice_load = 0;
};

// Terzaghi's balance is local: a layer goes quick when the hydraulic gradient across it reaches
// (rho_s - rho_w)(1 - n_layer)/rho_w. A deposited sample is not uniform: its loose free surface
// (and the floor layer) are more permeable than the bulk, so they take less of the pressure drop
// than their share of dL, and the bulk's own gradient exceeds the mean gradient dp/(gamma_w dL).
// The slice lines meet where the bulk layers go quick, so the intersection, read in the mean
// gradient, falls below the whole-sample classical value by about that ratio (docs/results.md
// has the measured figures). BulkBand measures it: the band from one d_max above the floor to
// one d_max below the top of the highest grain (YADE's band rule, as in reference_cases/yade/packing
// and the Carman-Kozeny cases; not dem::measure_packing's, which stops d_max below the mean free
// surface), its geometric porosity (exact sphere-slab volumes), and the band's gradient over the
// mean gradient, from the reference flow's grain forces (each grain's F_z counted by the fraction
// of its volume inside the band: in a fixed bed the grains carry the whole pressure-gradient
// force, sum F_z = G V over any volume).
struct BulkBand {
  bool valid = false;           // false when the sample is too thin for a band (z_hi <= z_lo)
  double z_lo = 0, z_hi = 0;    // m
  double porosity = 0;
  double gradient_ratio = 0;    // local gradient in the band / mean gradient over dL
  double i_c_analytic = 0;      // (rho_s - rho_w)(1 - porosity)/rho_w
  double i_c_local = 0;         // intersection i_c x gradient_ratio: the band's own gradient at the onset
};
// The band's limits: [d_max, grain_top - d_max] (empty when the sample is under 2 d_max high).
inline std::pair<double, double> bulk_band_limits(double d_max, double grain_top) { return {d_max, grain_top - d_max}; }
// positions/diameters/fz per grain (fz of the reference flow at mean gradient i_ref), the
// sample's horizontal area; the band [z_lo, z_hi].
BulkBand bulk_band(const std::vector<Vec3>& positions, const std::vector<double>& diameters,
                   const std::vector<double>& fz, double area, double z_lo, double z_hi, double rho_s,
                   double rho_w, double g, double i_ref, double i_c_intersection);

struct Stage {
  std::string name;
  double wall_time_s = 0;
  double peak_memory_mib = 0;
};

struct QuickResult {
  // sample
  std::vector<Vec3> positions;  // at i = 0, wrapped
  std::vector<double> diameters, submerged_weight;
  double sample_length = 0, area = 0;  // dL (see SampleTop), m and m^2
  double grain_top = 0;                // m, top of the highest grain (the lattice slab ends above it)
  geometry::SurfaceProfile surface;    // the free surface of the packing at rest
  bool rest_converged = false;         // the relaxation at i = 0 met its criteria
  double solid_above_sample = 0;       // fraction of the grains' volume above dL
  double bulk_porosity = 0;            // geometric, of BulkBand's band (bulk_equivalent's n)
  // 1 - (the sample's grains)/(A dL): every grain for bulk_equivalent and highest_grain, the
  // grains' volume inside [0, dL) for mean_surface
  double porosity_lattice = 0, porosity_geometric = 0;
  double submerged_weight_sample = 0;  // N, (rho_s - rho_w) g x the sample's grains' volume
  // flow
  Units units = Units::from_dx_tau(1, 1, 1, 1);
  FixedBedSolution reference;
  std::optional<FieldSnapshot> reference_fields;  // QuickSpec::keep_fields: the reference solve's fields
  double i_ref = 0;
  double reynolds_at_analytic = 0;  // Re = U d_mean / nu at the classical i_c, scaled from the reference
  std::vector<LinearityCheck> linearity;
  double linearity_deviation_total = 0, linearity_deviation_per_grain = 0;
  // flow.regime (coupling/inertia.hpp): the choice, and with "inertial" the solves at physical
  // gradients that the ramp interpolates between, their tau, and the interpolation's error: the
  // worst |F_k - interpolated| / W'_k at each interior solve, predicted from the others
  RegimeChoice regime;
  std::vector<LinearityCheck> inertial;
  double inertial_tau = 0;
  bool inertial_own_reference = false;  // a creeping-flow solve on the inertial bed (tau not free)
  double inertial_interpolation_error = std::numeric_limits<double>::quiet_NaN();
  // ramp
  std::vector<RampPoint> ramp;
  double sigma_bottom_0 = 0;  // Pa, bottom slice at i = 0 (normalization)
  std::vector<SliceFit> fits;
  double i_c_intersection = 0, i_c_intersection_spread = 0, i_c_zero_crossing = 0, i_c_zero_crossing_spread = 0;
  // Terzaghi's condition for the whole sample: the bottom slice's effective stress reaches zero
  // (its fitted line's zero crossing); NaN when the bottom slice has fewer than two fitted points.
  double i_c_terzaghi = std::numeric_limits<double>::quiet_NaN();
  // NaN when the ramp never moved the bulk (or any grain) up to i_max: there is no onset to report.
  double i_c_motion = NAN, i_c_motion_bracket_lo = NAN, i_c_motion_bracket_hi = NAN;
  double i_first_grain_motion = NAN;  // first ramp gradient at which any grain moved (surface grains)
  double i_c_analytic = 0, i_c_analytic_geometric = 0;
  double i_c_force_balance = 0;     // seepage force total = the sample's submerged weight
  double i_c_assembly_balance = 0;  // seepage force total = every grain's submerged weight (the whole assembly lifts)
  BulkBand bulk;
  std::vector<Stage> stages;
};

// The pipeline: the sample at rest and where it ends (measure_sample), the lattice and the
// fixed bed, the seepage forces at the reference gradient and the proportionality check, the
// ramp, then the detectors (the motion onset, fit_slices). Each stage's result is a member group
// of QuickResult.
QuickResult run_quick_condition(QuickSpec spec, Progress& progress);

// Where a sample at rest ends and what it holds (SampleTop), from its grains alone.
struct SampleGeometry {
  double area = 0;                 // m^2, lx ly
  double grain_top = 0;            // m, top of the highest grain
  geometry::SurfaceProfile surface;
  double bulk_porosity = 1;        // geometric, of BulkBand's band; 1 when the sample is too thin for one
  double sample_length = 0;        // dL, m
  double solid_above_sample = 0;   // fraction of the grains' volume above dL
  double solid_volume_sample = 0;  // m^3, the grains the sample counts (QuickResult::porosity_geometric)
  double porosity_geometric = 0;
};
// Throws InputError for bulk_equivalent on a sample too thin for a bulk band.
SampleGeometry measure_sample(const std::vector<geometry::Sphere>& spheres, double lx, double ly, SampleTop top);

// The slice detectors over a ramp: per slice the line through its normalized stress at the
// points marked fitted, and from the slices used (stress at rest >= 0.1 of the bottom's) their
// least-squares intersection and zero-crossing mean, each with its spread; terzaghi is the
// bottom slice's zero crossing (NaN with fewer than two fitted points).
struct SliceDetectors {
  std::vector<SliceFit> fits;
  double intersection = 0, intersection_spread = 0, zero_crossing = 0, zero_crossing_spread = 0;
  double terzaghi = std::numeric_limits<double>::quiet_NaN();
};
SliceDetectors fit_slices(const std::vector<RampPoint>& ramp, int slices, double sigma_bottom_0);

// The fixed bed's lattice: nodes_per_d_min across d_min, x and y periodic over the box, a slab
// [0, n_slab dx) holding every grain (n_slab dx >= grain_top) between buffer_nodes (at least 2)
// fluid layers and the two Zou-He faces. run_quick_condition's, and the convergence study's
// (tests/unit/coupling/steady_study.cpp).
struct BedLattice {
  geometry::Grid grid;
  int slab_lo = 0, slab_hi = 0;  // node layers of the slab
};
BedLattice bed_lattice(double lx, double ly, double d_min, double grain_top, double nodes_per_d_min, int buffer_nodes);

// Least-squares intersection of lines y = a_k + b_k x: the (x, y) minimizing
// sum_k (a_k + b_k x - y)^2. Returns false when the slopes are all equal.
bool line_intersection(const std::vector<double>& a, const std::vector<double>& b, double& x, double& y);

}  // namespace qs::coupling
