// coupling::bulk_band: the band's geometric porosity and its hydraulic gradient over the mean one,
// from per-grain forces counted by the fraction of each grain's volume inside the band.
#include <cmath>
#include <gtest/gtest.h>

#include "coupling/quick_condition.hpp"

namespace {

constexpr double kRhoS = 2600, kRhoW = 1000, kG = 9.81;

// A simple cubic stack of equal spheres (diameter d, spacing d), m x m per layer, `layers` high,
// centres at z = (l + 1/2) d; force F_l on every grain of layer l.
struct Stack {
  std::vector<qs::Vec3> pos;
  std::vector<double> d, fz;
  double area;
};
Stack stack(double d, int m, int layers, const std::vector<double>& layer_force) {
  Stack s;
  s.area = (m * d) * (m * d);
  for (int l = 0; l < layers; ++l)
    for (int a = 0; a < m; ++a)
      for (int b = 0; b < m; ++b) {
        s.pos.emplace_back((a + 0.5) * d, (b + 0.5) * d, (l + 0.5) * d);
        s.d.push_back(d);
        s.fz.push_back(layer_force[std::size_t(l)]);
      }
  return s;
}

TEST(BulkBand, UniformStackHasUnitGradientRatioAndItsPorosity) {
  const double d = 1e-3, i_ref = 1e-3;
  const int m = 3, layers = 6;
  // Uniform seepage: every grain carries gamma_w i_ref times its share of the volume (d^3).
  const double F = kRhoW * kG * i_ref * d * d * d;
  const Stack s = stack(d, m, layers, std::vector<double>(layers, F));
  const auto b = qs::coupling::bulk_band(s.pos, s.d, s.fz, s.area, d, (layers - 1) * d, kRhoS, kRhoW, kG, i_ref, 0.9);
  ASSERT_TRUE(b.valid);
  EXPECT_NEAR(b.porosity, 1 - M_PI / 6, 1e-12);
  EXPECT_NEAR(b.gradient_ratio, 1.0, 1e-12);
  EXPECT_NEAR(b.i_c_analytic, 1.6 * M_PI / 6, 1e-12);
  EXPECT_NEAR(b.i_c_local, 0.9, 1e-12);
}

TEST(BulkBand, DenseLayersCarryMoreOfTheGradient) {
  // Top and bottom layers take half the force of the middle ones: the band over the middle
  // layers sees 1 / (mean share) times the mean gradient.
  const double d = 1e-3, i_ref = 2e-3;
  const int m = 2, layers = 6;
  std::vector<double> w{0.5, 1, 1, 1, 1, 0.5};
  double sum = 0;
  for (double x : w) sum += x;
  const double total = kRhoW * kG * i_ref * (m * d) * (m * d) * (layers * d);  // sum F_z = dp A
  std::vector<double> f;
  for (double x : w) f.push_back(total * x / sum / (m * m));
  const Stack s = stack(d, m, layers, f);
  const auto b = qs::coupling::bulk_band(s.pos, s.d, s.fz, s.area, d, (layers - 1) * d, kRhoS, kRhoW, kG, i_ref, 0.9);
  const double expected = (4.0 / sum) / (4.0 / layers);  // middle share of the force over its share of dL
  EXPECT_NEAR(b.gradient_ratio, expected, 1e-12);
  EXPECT_NEAR(b.i_c_local, 0.9 * expected, 1e-12);
  // The whole sample: the ratio is the force balance, 1.
  const auto all = qs::coupling::bulk_band(s.pos, s.d, s.fz, s.area, 0, layers * d, kRhoS, kRhoW, kG, i_ref, 0.9);
  EXPECT_NEAR(all.gradient_ratio, 1.0, 1e-12);
}

TEST(BulkBand, GrainCutByTheBandCountsByItsVolumeInside) {
  const double d = 1e-3, i_ref = 1e-3;
  const std::vector<qs::Vec3> pos{{0.5e-3, 0.5e-3, 1e-3}};
  const std::vector<double> D{d}, F{1e-6};
  const double area = 1e-6;
  // The band's lower plane through the centre: half the sphere, half its force.
  const auto b = qs::coupling::bulk_band(pos, D, F, area, 1e-3, 2e-3, kRhoS, kRhoW, kG, i_ref, 1.0);
  EXPECT_NEAR(b.porosity, 1 - (M_PI / 12 * d * d * d) / (area * 1e-3), 1e-12);
  EXPECT_NEAR(b.gradient_ratio, 0.5e-6 / (kRhoW * kG * i_ref * area * 1e-3), 1e-12);
}

TEST(BulkBand, TooThinASampleHasNoBand) {
  const std::vector<qs::Vec3> pos{{0, 0, 0.5e-3}};
  const auto b = qs::coupling::bulk_band(pos, {1e-3}, {1.0}, 1e-6, 0.8e-3, 0.2e-3, kRhoS, kRhoW, kG, 1e-3, 1.0);
  EXPECT_FALSE(b.valid);
}

}  // namespace
