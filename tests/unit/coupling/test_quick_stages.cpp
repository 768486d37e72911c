// The quick condition's pure stages: where a sample ends (measure_sample) and the slice detectors
// (fit_slices), on samples and ramps whose answer is known in closed form.
#include <cmath>
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "coupling/quick_condition.hpp"

namespace {

using qs::coupling::SampleTop;

// A simple cubic stack of spheres of diameter d at spacing d, m x m per layer, `full` complete
// layers and on top of them one layer holding every other sphere (a loose top) when `half_top`.
std::vector<qs::geometry::Sphere> stack(double d, int m, int full, bool half_top) {
  std::vector<qs::geometry::Sphere> s;
  for (int l = 0; l < full + (half_top ? 1 : 0); ++l)
    for (int a = 0; a < m; ++a)
      for (int b = 0; b < m; ++b)
        if (l < full || (a + b) % 2 == 0) s.push_back({qs::Vec3((a + 0.5) * d, (b + 0.5) * d, (l + 0.5) * d), d / 2});
  return s;
}

constexpr double kD = 1e-3;
constexpr int kM = 4;
const double kSolid = M_PI / 6;  // solid fraction of the simple cubic stack

TEST(MeasureSample, BulkEquivalentIsTheUniformStackHoldingEveryGrain) {
  // 6 full layers and a half-filled top: the bulk band (d above the floor to d below the top)
  // holds whole layers only, so n_bulk = 1 - pi/6, and the uniform sample at that porosity holding
  // the 6.5 layers' grains is 6.5 d high: the half layer counts as half a layer.
  const auto g = qs::coupling::measure_sample(stack(kD, kM, 6, true), kM * kD, kM * kD, SampleTop::bulk_equivalent);
  EXPECT_NEAR(g.bulk_porosity, 1 - kSolid, 1e-12);
  EXPECT_NEAR(g.sample_length, 6.5 * kD, 1e-12 * kD);
  EXPECT_NEAR(g.porosity_geometric, 1 - kSolid, 1e-12);  // every grain over A dL: the bulk's
  EXPECT_NEAR(g.grain_top, 7 * kD, 1e-15);
  // Half of each top-layer sphere lies above 6.5 d: (m^2/2)(V/2) of (6.5 m^2) V.
  EXPECT_NEAR(g.solid_above_sample, 0.25 / 6.5, 1e-12);
}

TEST(MeasureSample, HighestGrainPutsTheLooseTopIntoThePorosity) {
  const auto g = qs::coupling::measure_sample(stack(kD, kM, 6, true), kM * kD, kM * kD, SampleTop::highest_grain);
  EXPECT_NEAR(g.sample_length, 7 * kD, 1e-15);
  EXPECT_NEAR(g.porosity_geometric, 1 - kSolid * 6.5 / 7, 1e-12);
  EXPECT_NEAR(g.solid_above_sample, 0, 1e-12);
}

TEST(MeasureSample, AUniformStackIsItsOwnBulkEquivalent) {
  const auto g = qs::coupling::measure_sample(stack(kD, kM, 5, false), kM * kD, kM * kD, SampleTop::bulk_equivalent);
  EXPECT_NEAR(g.sample_length, 5 * kD, 1e-12 * kD);
  EXPECT_NEAR(g.solid_above_sample, 0, 1e-12);
}

TEST(MeasureSample, ASampleTooThinForABulkBandIsBadInputForBulkEquivalent) {
  // Two layers: one d_max from the floor and from the top leaves no band.
  const auto s = stack(kD, kM, 2, false);
  EXPECT_THROW(qs::coupling::measure_sample(s, kM * kD, kM * kD, SampleTop::bulk_equivalent), qs::InputError);
  EXPECT_NO_THROW(qs::coupling::measure_sample(s, kM * kD, kM * kD, SampleTop::highest_grain));
}

// A ramp whose slice lines are known: slice s's normalized stress is a_s + b_s i at the static
// points, every line through (x0, y0); one moving point off every line, not fitted.
std::vector<qs::coupling::RampPoint> ramp(const std::vector<double>& a, double x0, double y0, double sigma0) {
  std::vector<qs::coupling::RampPoint> out;
  for (int k = 0; k <= 6; ++k) {
    qs::coupling::RampPoint p;
    p.i = 0.1 * k;
    p.fitted = k < 6;
    for (std::size_t s = 0; s < a.size(); ++s) {
      qs::dem::SliceStress st;
      st.z_min = double(s);
      st.z_max = double(s + 1);
      const double b = (y0 - a[s]) / x0;
      st.sigma_zz = sigma0 * (p.fitted ? a[s] + b * p.i : 5.0);
      p.stress.push_back(st);
    }
    out.push_back(p);
  }
  return out;
}

TEST(FitSlices, TheIntersectionIsTheLinesCommonPoint) {
  // Three slices (normalized stress 1, 0.6, 0.3 at rest) whose lines meet at i = 0.9, y = 0.05,
  // and a nearly empty top slice (0.05 at rest, under 0.1 of the bottom's) with its own line.
  const double sigma0 = 120.0;
  const std::vector<double> a{1.0, 0.6, 0.3, 0.05};
  const auto d = qs::coupling::fit_slices(ramp(a, 0.9, 0.05, sigma0), 4, sigma0);
  ASSERT_EQ(d.fits.size(), 4u);
  EXPECT_NEAR(d.intersection, 0.9, 1e-12);
  EXPECT_NEAR(d.intersection_spread, 0, 1e-12);
  EXPECT_FALSE(d.fits[3].used);  // nearly empty at rest: fitted, not in the detectors
  EXPECT_EQ(d.fits[0].points_used, 6);  // the moving point is not fitted
  // Zero crossings -a/b of the used slices, b = (0.05 - a)/0.9; the bottom one is Terzaghi's.
  double mean = 0;
  for (int s = 0; s < 3; ++s) {
    const double b = (0.05 - a[s]) / 0.9;
    EXPECT_NEAR(d.fits[s].zero_crossing, -a[s] / b, 1e-12);
    mean += -a[s] / b / 3;
  }
  EXPECT_NEAR(d.zero_crossing, mean, 1e-12);
  EXPECT_NEAR(d.terzaghi, -a[0] / ((0.05 - a[0]) / 0.9), 1e-12);
}

TEST(FitSlices, LinesThroughZeroAtOneGradientAgreeOnIt) {
  // A homogeneous sample: every slice reaches zero stress at the same gradient.
  const auto d = qs::coupling::fit_slices(ramp({1.0, 0.7, 0.4}, 1.04, 0.0, 50.0), 3, 50.0);
  EXPECT_NEAR(d.intersection, 1.04, 1e-12);
  EXPECT_NEAR(d.zero_crossing, 1.04, 1e-12);
  EXPECT_NEAR(d.zero_crossing_spread, 0, 1e-12);
  EXPECT_NEAR(d.terzaghi, 1.04, 1e-12);
}

TEST(LineIntersection, MeetsLinesThroughOnePointThere) {
  // y = a_k + b_k x through (0.9, 0.2): a_k = 0.2 - 0.9 b_k.
  const std::vector<double> b{-1.0, -0.5, -2.0}, a{0.2 + 0.9, 0.2 + 0.45, 0.2 + 1.8};
  double x = 0, y = 0;
  ASSERT_TRUE(qs::coupling::line_intersection(a, b, x, y));
  EXPECT_NEAR(x, 0.9, 1e-12);
  EXPECT_NEAR(y, 0.2, 1e-12);
}

TEST(LineIntersection, LeastSquaresPointOfLinesThatMissIt) {
  // Two lines meet at one point: the least-squares point is that point; a third line off it moves
  // the point to the normal equations' answer.
  std::vector<double> a{1.0, 0.0}, b{-1.0, 1.0};
  double x = 0, y = 0;
  ASSERT_TRUE(qs::coupling::line_intersection(a, b, x, y));
  EXPECT_NEAR(x, 0.5, 1e-12);
  EXPECT_NEAR(y, 0.5, 1e-12);
  a.push_back(0.1);
  b.push_back(0.0);  // y = 0.1
  ASSERT_TRUE(qs::coupling::line_intersection(a, b, x, y));
  // min over (x, y) of (1 - x - y)^2 + (x - y)^2 + (0.1 - y)^2: d/dx gives 2x = 1, d/dy 3y = 1.1.
  EXPECT_NEAR(x, 0.5, 1e-12);
  EXPECT_NEAR(y, 1.1 / 3, 1e-12);
}

TEST(LineIntersection, ParallelLinesHaveNone) {
  double x = 0, y = 0;
  EXPECT_FALSE(qs::coupling::line_intersection({1.0, 2.0}, {0.5, 0.5}, x, y));
  EXPECT_FALSE(qs::coupling::line_intersection({1.0}, {0.5}, x, y));
}

TEST(FitSlices, TerzaghiIsNaNWithoutTwoFittedPoints) {
  auto r = ramp({1.0, 0.5}, 1.0, 0.0, 10.0);
  for (std::size_t k = 1; k < r.size(); ++k) r[k].fitted = false;
  EXPECT_TRUE(std::isnan(qs::coupling::fit_slices(r, 2, 10.0).terzaghi));
}

}  // namespace
