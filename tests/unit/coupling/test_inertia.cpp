// coupling/inertia.hpp: the regime's choice, the Reynolds number it is made on, and the per-grain
// interpolation between inertial solves, on inputs whose answers are known.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "coupling/inertia.hpp"

namespace {

using qs::Vec3;
using qs::coupling::InertialForces;

TEST(Inertia, KozenyReynoldsIsKozenyCarmansVelocityTimesTheMeanDiameter) {
  // n = 0.4, d = 1 mm, i = 1: k = 1e-6 0.064 / (180 0.36) m^2, U = k g / nu, Re = U d / nu.
  const double k = 1e-6 * 0.064 / (180 * 0.36), U = k * 9.81 / 1e-6;
  EXPECT_NEAR(qs::coupling::kozeny_reynolds(0.4, 1e-3, 1e-3, 1.0, 9.81, 1e-6), U * 1e-3 / 1e-6, 1e-12);
  // Re grows as d^3 at a fixed gradient (U as d^2): a 2.5x coarser sand, 15.6x the Reynolds number
  const double r1 = qs::coupling::kozeny_reynolds(0.35, 0.6e-3, 0.6e-3, 1.0, 9.81, 1e-6);
  const double r25 = qs::coupling::kozeny_reynolds(0.35, 1.5e-3, 1.5e-3, 1.0, 9.81, 1e-6);
  EXPECT_NEAR(r25 / r1, std::pow(2.5, 3), 1e-9);
}

TEST(Inertia, AutoTakesTheInertialPathOnlyAboveTheThreshold) {
  // the predicted error grows with Re: find the Reynolds number where it crosses the threshold
  double lo = 1e-6, hi = 1e6;
  for (int k = 0; k < 200; ++k) {
    const double mid = std::sqrt(lo * hi);
    (qs::coupling::predicted_linear_error(mid) > qs::coupling::kInertialThreshold ? hi : lo) = mid;
  }
  EXPECT_EQ(qs::coupling::choose_regime("auto", 0.99 * lo).ran, "stokes");
  EXPECT_EQ(qs::coupling::choose_regime("auto", 1.01 * hi).ran, "inertial");
  // asked for, a regime runs whatever the Reynolds number, and says so
  EXPECT_EQ(qs::coupling::choose_regime("stokes", 1e3).ran, "stokes");
  EXPECT_EQ(qs::coupling::choose_regime("inertial", 1e-3).ran, "inertial");
  EXPECT_NE(qs::coupling::choose_regime("auto", 1.0).why.find("Re = 1"), std::string::npos);
  EXPECT_THROW(qs::coupling::choose_regime("forchheimer", 1.0), std::invalid_argument);
}

TEST(Inertia, AutoPicksStokesForThePaperSandAndInertialForACoarseOne) {
  // the paper-200 scene's sample (n 0.3537, Sauter 0.586 mm, mean 0.559 mm, classical i_c 1.034)
  // and the same column of 1-2 mm grains (n 0.366, 1.464 / 1.396 mm, i_c 1.014), as
  // validation/inertial_study.py deposits them
  const double re_paper = qs::coupling::kozeny_reynolds(0.3537, 0.586e-3, 0.559e-3, 1.034, 9.81, 1e-6);
  const double re_coarse = qs::coupling::kozeny_reynolds(0.366, 1.464e-3, 1.396e-3, 1.014, 9.81, 1e-6);
  EXPECT_NEAR(re_paper, 1.15, 0.01);  // result.json regime.reynolds_estimate of that run
  EXPECT_EQ(qs::coupling::choose_regime("auto", re_paper).ran, "stokes");
  EXPECT_EQ(qs::coupling::choose_regime("auto", re_coarse).ran, "inertial");
}

TEST(Inertia, InterpolationIsExactForADepartureLinearInEachSegment) {
  // two grains; reference F = (0, 0, 1) and (1, 0, 2) at i_ref = 0.01; solved forces with a
  // departure D(i) = (0, 0, c i^2): the interpolant passes through every solve, is D = 0 at 0,
  // and between solves lies on the chord
  const std::vector<Vec3> ref{Vec3(0, 0, 1), Vec3(1, 0, 2)};
  const double i_ref = 0.01, c = 3.0;
  InertialForces f(ref, i_ref);
  EXPECT_TRUE(f.empty());
  const auto solved = [&](double i) {
    std::vector<Vec3> F;
    for (const auto& r : ref) F.push_back((i / i_ref) * r + Vec3(0, 0, c * i * i));
    return F;
  };
  for (double i : {0.5, 1.0, 1.5}) f.add(i, solved(i));
  for (double i : {0.5, 1.0, 1.5}) {
    const auto F = f.at(i), S = solved(i);
    for (std::size_t k = 0; k < F.size(); ++k) EXPECT_NEAR((F[k] - S[k]).norm(), 0, 1e-12) << i;
  }
  // on the chord between 0.5 and 1.0, at 0.75: D = c (0.25 + 1) / 2
  EXPECT_NEAR(f.at(0.75)[1][2], 75 * 2 + c * (0.25 + 1.0) / 2, 1e-12);
  // below the first solve: the chord from D(0) = 0
  EXPECT_NEAR(f.at(0.25)[0][2], 25 + 0.5 * c * 0.25, 1e-12);
  // beyond the last: along the last segment
  EXPECT_NEAR(f.at(2.0)[0][2], 200 + c * (1.0 + 2 * (2.25 - 1.0)), 1e-12);
  // at i = 0 the force vanishes
  EXPECT_NEAR(f.at(0.0)[1].norm(), 0, 1e-15);
  // solves out of order, or of the wrong size, are refused
  EXPECT_THROW(f.add(1.2, solved(1.2)), std::invalid_argument);
  EXPECT_THROW(f.add(2.0, {Vec3(0, 0, 1)}), std::invalid_argument);
}

}  // namespace
