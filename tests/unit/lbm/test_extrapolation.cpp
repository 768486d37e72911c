// Reduced rank extrapolation of a fixed-point iteration (lbm/extrapolation.hpp, issue 14): on an
// affine map x <- T x + b whose error lies in k modes, order k finds the fixed point from k + 2
// iterates (to round-off); with more modes than the order it still never does worse than the
// last iterate in the residual it minimizes, and the state is taken as is (no copy of the rule).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "lbm/extrapolation.hpp"

using qs::lbm::StateExtrapolation;

namespace {

// x_n = x* + sum_m a_m r_m^n v_m with orthogonal-ish random modes v_m.
struct Affine {
  std::vector<double> fixed;
  std::vector<std::vector<double>> modes;
  std::vector<double> rates, amplitudes;
  std::vector<double> at(int n) const {
    std::vector<double> x = fixed;
    for (std::size_t m = 0; m < modes.size(); ++m)
      for (std::size_t e = 0; e < x.size(); ++e) x[e] += amplitudes[m] * std::pow(rates[m], n) * modes[m][e];
    return x;
  }
};

Affine make(const std::vector<double>& rates, std::size_t dim, unsigned seed) {
  std::mt19937 g(seed);
  std::normal_distribution<double> N(0, 1);
  Affine a;
  a.fixed.resize(dim);
  for (auto& x : a.fixed) x = N(g);
  for (double r : rates) {
    std::vector<double> v(dim);
    for (auto& x : v) x = N(g);
    a.modes.push_back(v);
    a.rates.push_back(r);
    a.amplitudes.push_back(0.1 + 0.01 * double(a.modes.size()));
  }
  return a;
}

double distance(const std::vector<double>& x, const std::vector<double>& y) {
  double s = 0, n = 0;
  for (std::size_t e = 0; e < x.size(); ++e) {
    s += (x[e] - y[e]) * (x[e] - y[e]);
    n += y[e] * y[e];
  }
  return std::sqrt(s / n);
}

}  // namespace

TEST(StateExtrapolation, RemovesAsManyModesAsItsOrderExactly) {
  for (int k : {1, 2, 3, 5}) {
    std::vector<double> rates;
    for (int m = 0; m < k; ++m) rates.push_back(0.99 - 0.15 * m);  // slow modes, 0.99 the slowest
    const Affine a = make(rates, 200, 7u + unsigned(k));
    StateExtrapolation ex(k);
    for (int n = 0; n < k + 2; ++n) EXPECT_EQ(ex.add(a.at(n)), n == k + 1);
    const auto x = ex.extrapolate();
    EXPECT_LT(distance(x, a.fixed), 1e-9) << "order " << k;
    EXPECT_GT(distance(a.at(k + 1), a.fixed), 1e-3) << "order " << k;  // the plain iterate is far
    EXPECT_FALSE(ex.ready());  // a cycle starts afresh
  }
}

TEST(StateExtrapolation, MoreModesThanTheOrderStillGainsOnTheSlowOne) {
  // one slow mode, two faster ones: order 1 takes out most of the slow one
  const Affine a = make({0.995, 0.5, 0.3}, 300, 3u);
  StateExtrapolation ex(1);
  for (int n = 20; n < 23; ++n) ex.add(a.at(n));  // the fast modes have decayed by n = 20
  const auto x = ex.extrapolate();
  EXPECT_LT(distance(x, a.fixed), 0.05 * distance(a.at(22), a.fixed));
  EXPECT_LT(ex.residual_ratio(), 0.05);
}

TEST(StateExtrapolation, KeepsTheLatestStatesAndRejectsMismatchedSizes) {
  StateExtrapolation ex(1);
  const Affine a = make({0.9}, 50, 11u);
  for (int n = 0; n < 6; ++n) ex.add(a.at(n));  // holds the last order + 2 = 3: 3, 4, 5
  EXPECT_EQ(ex.held().size(), 3u);
  EXPECT_LT(distance(ex.extrapolate(), a.fixed), 1e-10);
  ex.add(a.at(0));
  EXPECT_THROW(ex.add(std::vector<double>(49, 0.0)), std::invalid_argument);
  EXPECT_THROW(StateExtrapolation(0), std::invalid_argument);
}

TEST(StateExtrapolation, AStationaryStateIsLeftAlone) {
  // every held state equal (the differences vanish): the last state comes back unchanged
  StateExtrapolation ex(2);
  const std::vector<double> x(10, 0.25);
  for (int n = 0; n < 4; ++n) ex.add(x);
  const auto y = ex.extrapolate();
  for (std::size_t e = 0; e < x.size(); ++e) EXPECT_EQ(y[e], x[e]);
}
