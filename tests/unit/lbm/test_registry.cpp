// Every registered solid boundary, the shipped ones and any built in with QS_EXTRA_SCHEMES (make
// try-scheme): what holds for any consistent bounce-back rule, whatever its wall distance q.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "lbm/registry.hpp"
#include "lbm/schemes.hpp"
#include "lbm/solver.hpp"

using namespace qs::lbm;

namespace {

template <class L>
struct ToGtest;
template <class... T>
struct ToGtest<TypeList<T...>> {
  using type = ::testing::Types<T...>;
};

template <class S>
class SolidBoundary : public ::testing::Test {};
TYPED_TEST_SUITE(SolidBoundary, ToGtest<SolidBoundaries>::type);

// A periodic box with a block of solid and wall distances spread over (0, 1]: every branch of a
// q-dependent rule runs.
DomainSpec block_domain() {
  DomainSpec d;
  d.nx = d.ny = d.nz = 10;
  d.solid.assign(1000, -1);
  for (int k = 3; k < 7; ++k)
    for (int j = 3; j < 7; ++j)
      for (int i = 4; i < 7; ++i) d.solid[i + 10 * (j + 10 * k)] = 0;
  d.n_objects = 1;
  d.wall_distance = [](int i, int j, int k, const int dir[3], int) {
    const unsigned h = unsigned(i * 73856093 ^ j * 19349663 ^ k * 83492791 ^ (dir[0] + 2) * 7 ^ (dir[1] + 2) * 31 ^
                                (dir[2] + 2) * 127);
    return 0.02 + 0.98 * double(h % 1000) / 999.0;
  };
  return d;
}

}  // namespace

// A uniform state has nothing to interpolate: the populations a rule returns are the ones it was
// given, for every q. Rule weights that do not sum to one create or destroy mass here.
TYPED_TEST(SolidBoundary, ReturnsAUniformStateUnchanged) {
  using S = TypeParam;
  const Topology t(block_domain());
  const std::size_t N = t.stride();
  std::vector<double> A(std::size_t(d3q19::Q) * N, 0.037);
  for (const Link& l : t.links()) {
    const double f = S::template incoming<double>(A.data(), N, t.nbr(), std::size_t(l.node), l.q, l);
    ASSERT_NEAR(f, 0.037, 1e-15) << S::info.name << ": link at node " << l.node << ", q = " << l.qw;
  }
}

// Fluid at rest stays at rest: no force, no velocity, no mass change, at any wall distance.
TYPED_TEST(SolidBoundary, KeepsTheRestStateAtRest) {
  using S = TypeParam;
  const Topology t(block_domain());
  auto s = make_solver(t, {"trt", std::string(S::info.name), "zou_he", "double"}, {});
  const double m0 = s->moments().mass;
  s->step(200);
  EXPECT_LT(s->health().u_max, 1e-15) << S::info.name;
  EXPECT_NEAR(s->moments().mass / m0, 1.0, 1e-13) << S::info.name;
  const auto f = s->object_forces({});
  EXPECT_LT(std::abs(f[0].force[0]) + std::abs(f[0].force[1]) + std::abs(f[0].force[2]), 1e-13) << S::info.name;
}

// Driven flow past the block stays finite and is pushed along the drive by it (a rule that
// returns momentum the wrong way, or amplifies it, fails here before any validation case).
TYPED_TEST(SolidBoundary, DragOpposesTheFlowAndStaysBounded) {
  using S = TypeParam;
  const Topology t(block_domain());
  auto s = make_solver(t, {"trt", std::string(S::info.name), "zou_he", "double"}, {});
  const double G = 1e-6;
  s->set_body_force({0, 0, G});
  s->step(3000);
  const auto h = s->health();
  ASSERT_TRUE(std::isfinite(h.u_max) && h.u_max < 1e-2) << S::info.name;
  const auto f = s->object_forces({});
  const double drive = G * double(t.size());
  // The force on the block points along the drive; after 3000 steps (several viscous times of
  // the 10-node box) it carries most of it. The exact balance holds only for mass-conserving
  // rules at steady state (test_conservation), so the bound here is loose: 0.5 to 1.5 of the drive.
  EXPECT_GT(f[0].force[2] / drive, 0.5) << S::info.name;
  EXPECT_LT(f[0].force[2] / drive, 1.5) << S::info.name;
}

// The card's traits are consistent with what the registry reports.
TYPED_TEST(SolidBoundary, CardIsRegistered) {
  using S = TypeParam;
  const auto& i = scheme_info("solid_boundary", S::info.name);
  EXPECT_EQ(i.name, S::info.name);
  EXPECT_GT(i.claimed_order, 0) << "a solid boundary states the order the harness holds it to";
  EXPECT_GT(i.validation_tau, 0.5);
}
