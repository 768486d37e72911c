#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "dem/packing.hpp"
#include "dem/placement.hpp"
#include "dem/psd.hpp"
#include "dem/simulation.hpp"
#include "io/spheres_csv.hpp"

using qs::Vec3;
using namespace qs::dem;

namespace {
// A small deposited column: frictionless deposition, then friction 0.3 and relax again (the
// packing scene's protocol). Softer springs (k_n = 1e3 N/m) keep the test quick; the statics do
// not depend on k_n.
Simulation deposit(int n, double lx, std::uint64_t seed, const RelaxCriteria& crit) {
  const BetaGrading grading{0.4e-3, 0.8e-3, 2.0, 2.0};
  const auto d = sample_diameters(grading, static_cast<std::size_t>(n), seed);
  Simulation sim(place_on_grid(d, 2600.0, lx, lx, seed), Box{lx, lx}, ContactLaw{1.0e3, 0.5, 1.0, 0.0});
  const auto r1 = sim.relax(crit);
  EXPECT_TRUE(r1.converged);
  sim.set_friction(0.3);
  const auto r2 = sim.relax(crit);
  EXPECT_TRUE(r2.converged);
  return sim;
}

void check_column(const Simulation& sim, int slices) {
  // Static balance: sigma_zz of a slice equals the slice-averaged weight above per unit area
  // exactly when every grain is in equilibrium; the residual is of the order of the unbalanced
  // force ratio (1e-3 here). The issue asks for 2%.
  constexpr double kRelTol = 0.02;
  const double h = sim.top();
  const auto prof = sim.stress_profile(slices, 0.0, h);
  double sum = 0.0;
  for (const auto& s : prof) {
    ASSERT_GT(s.weight_above, 0.0);
    EXPECT_NEAR(s.sigma_zz / s.weight_above - 1.0, 0.0, kRelTol) << "slice " << s.z_min << "-" << s.z_max;
    std::printf("slice %.3f-%.3f mm: sigma_zz %.4f Pa, weight above %.4f Pa, error %+.2e\n", s.z_min * 1e3,
                s.z_max * 1e3, s.sigma_zz, s.weight_above, s.sigma_zz / s.weight_above - 1.0);
    sum += s.sigma_zz * (s.z_max - s.z_min);
  }
  const qs::Mat3 whole = sim.stress_tensor(0.0, h);
  const auto one = sim.stress_profile(1, 0.0, h).front();
  EXPECT_NEAR(whole(2, 2) / one.weight_above - 1.0, 0.0, kRelTol);
  // Slices add up to the whole: an identity of the branch split, so only rounding remains.
  EXPECT_NEAR(sum / h / whole(2, 2) - 1.0, 0.0, 1e-12);
  // Total weight on the floor: sum of floor normal forces = sum of m g (same tolerance).
  double floor = 0.0, weight = 0.0;
  for (const auto& c : sim.contacts())
    if (c.j < 0) floor += c.force.z();
  for (const auto& f : sim.body_forces()) weight -= f.z();
  EXPECT_NEAR(floor / weight - 1.0, 0.0, kRelTol);
}
}  // namespace

TEST(StaticColumn, SliceStressEqualsWeightAbove) {
  const auto sim = deposit(120, 2.0e-3, 1, RelaxCriteria{1e-3, 1e-7, 2'000'000, 200});
  check_column(sim, 5);
  const auto pm = measure_packing(sim);
  std::printf("porosity %.4f coordination %.3f steps %lld\n", pm.porosity, pm.coordination, sim.steps());
}

TEST(StaticColumn, NarrowColumnThroughItsOwnImages) {
  // lx = 1.05 d_max: one cell, grains touch their own periodic images and meet neighbours
  // through several images; the statics must still close.
  const auto sim = deposit(12, 0.84e-3, 2, RelaxCriteria{1e-3, 1e-7, 2'000'000, 200});
  check_column(sim, 3);
}

TEST(StaticColumn, SeepageBodyForcesReduceWeightAbove) {
  // Under an upward body force (half the weight, as seepage would) the column re-equilibrates
  // and the slices still match the weight_above computed from the forces now applied.
  auto sim = deposit(120, 2.0e-3, 1, RelaxCriteria{1e-3, 1e-7, 2'000'000, 200});
  std::vector<Vec3> f;
  for (double m : sim.grains().m) f.push_back(Vec3(0, 0, -0.5 * m * sim.gravity()));
  sim.set_body_forces(f);
  sim.set_reference();
  const auto r = sim.relax(RelaxCriteria{1e-3, 1e-7, 2'000'000, 200});
  EXPECT_TRUE(r.converged);
  check_column(sim, 5);
  EXPECT_LT(sim.max_displacement(), 0.1 * 0.4e-3);  // a relief of load barely moves a packed column
}

TEST(Determinism, SameSceneSameSpheresBitForBit) {
  auto run = [](const std::filesystem::path& p) {
    const BetaGrading grading{0.4e-3, 0.8e-3, 2.0, 2.0};
    const auto d = sample_diameters(grading, 60, 5);
    Simulation sim(place_on_grid(d, 2600.0, 2e-3, 2e-3, 5), Box{2e-3, 2e-3}, ContactLaw{1.0e3, 0.5, 1.0, 0.3});
    sim.run(40000);
    std::vector<qs::io::SphereRow> rows;
    const auto x = sim.wrapped_positions();
    for (std::size_t i = 0; i < x.size(); ++i) rows.push_back({x[i].x(), x[i].y(), x[i].z(), sim.grains().d[i]});
    qs::io::write_spheres_csv(p, rows);
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  const auto dir = std::filesystem::temp_directory_path() / "qs_dem_determinism";
  const std::string a = run(dir / "a.csv"), b = run(dir / "b.csv");
  EXPECT_GT(a.size(), 100u);
  EXPECT_EQ(a, b);
  std::filesystem::remove_all(dir);
}
