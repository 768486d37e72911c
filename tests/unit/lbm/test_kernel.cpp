// The simd sweep (SchemeChoice::kernel = "simd", the default) against the node-by-node reference
// kernel it replaced: same populations, fields and momentum-exchange forces after 100 steps on a
// small packing with every path of the sweep in use (pulls that are runs and pulls that are
// gathers, links to spheres and to walls, Zou-He / regularized pressure faces, a body force
// confined to some layers, the tail of nodes past the last whole block, streaming stores).
// The two kernels do the same operations in the same order per node, but the vectorized code
// may contract a different set of multiply-adds into FMAs: round-off, 1e-13 in double over 100
// steps (the populations are 1e-5 to 1e-3), 1e-6 in float.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "lbm/solver.hpp"
#include "lbm/topology.hpp"

using namespace qs::lbm;

namespace {

struct Sphere {
  double x, y, z, r;
};

// nx x ny x nz, walls on x, periodic y, z periodic or pressure; a few spheres (one cut by the
// periodic y faces), and their exact wall distances for Bouzidi.
DomainSpec packing(Face z) {
  DomainSpec d;
  d.nx = 21;
  d.ny = 18;
  d.nz = 23;  // 21 x 18 x 23 minus the spheres: a node count that is no multiple of 8 or 16
  d.x = Face::wall;
  d.y = Face::periodic;
  d.z = z;
  static const std::vector<Sphere> spheres = {
      {6.3, 5.1, 7.2, 3.6}, {14.2, 11.7, 8.9, 4.1}, {9.8, 16.4, 15.3, 3.3}, {15.1, 4.2, 17.6, 2.9}, {4.4, 12.0, 18.1, 2.4}};
  d.n_objects = int(spheres.size());
  d.solid.assign(std::size_t(d.nx) * d.ny * d.nz, -1);
  auto dy_periodic = [&](double dy) { return dy - d.ny * std::round(dy / d.ny); };
  for (int k = 0; k < d.nz; ++k)
    for (int j = 0; j < d.ny; ++j)
      for (int i = 0; i < d.nx; ++i)
        for (std::size_t s = 0; s < spheres.size(); ++s) {
          const double dx = i + 0.5 - spheres[s].x, dy = dy_periodic(j + 0.5 - spheres[s].y),
                       dz = k + 0.5 - spheres[s].z;
          if (dx * dx + dy * dy + dz * dz < spheres[s].r * spheres[s].r) {
            d.solid[i + std::size_t(d.nx) * (j + std::size_t(d.ny) * k)] = int32_t(s);
            break;
          }
        }
  d.wall_distance = [d_ny = d.ny](int i, int j, int k, const int dir[3], int object) {
    const Sphere& s = spheres[std::size_t(object)];
    double p[3] = {i + 0.5 - s.x, j + 0.5 - s.y, k + 0.5 - s.z};
    p[1] -= d_ny * std::round(p[1] / d_ny);
    // |p + t c| = r, smallest t in (0, 1].
    const double a = dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2];
    const double b = 2 * (p[0] * dir[0] + p[1] * dir[1] + p[2] * dir[2]);
    const double c = p[0] * p[0] + p[1] * p[1] + p[2] * p[2] - s.r * s.r;
    const double disc = std::max(0.0, b * b - 4 * a * c);
    const double t = (-b - std::sqrt(disc)) / (2 * a);
    return std::min(1.0, std::max(1e-3, t));
  };
  return d;
}

struct State {
  std::vector<double> g, rho, u;
  std::vector<ObjectForce> forces;
};

State run(const Topology& t, SchemeChoice sc, const std::string& kernel, bool pressure) {
  sc.kernel = kernel;
  CollisionParams p;
  p.tau = 0.8;
  p.bulk_tau = 0.9;
  auto s = make_solver(t, sc, p);
  EXPECT_EQ(s->schemes().kernel, kernel);
  if (pressure) {
    s->set_pressure_densities(1.002, 0.998);
    s->initialize(1.002, 0.998, {0, 0, 1e-3});
  }
  s->set_body_force({2e-6, -1e-6, 4e-6});
  s->set_body_force_layers(3, t.nz() - 5);
  s->step(100);
  State out;
  s->populations(out.g);
  s->fields(out.rho, out.u);
  std::vector<std::array<double, 3>> centres(std::size_t(t.n_objects()), {10.0, 9.0, 11.0});
  out.forces = s->object_forces(centres);
  return out;
}

double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

void expect_same(const State& a, const State& b, double tol, const std::string& what) {
  ASSERT_EQ(a.g.size(), b.g.size());
  double eg = 0, er = 0, eu = 0;
  for (std::size_t i = 0; i < a.g.size(); ++i) eg = std::max(eg, std::abs(a.g[i] - b.g[i]));
  for (std::size_t i = 0; i < a.rho.size(); ++i) er = std::max(er, std::abs(a.rho[i] - b.rho[i]));
  for (std::size_t i = 0; i < a.u.size(); ++i) eu = std::max(eu, std::abs(a.u[i] - b.u[i]));
  // The states are not trivial: populations up to ~1e-3 (pressure faces) or ~4e-5 (periodic).
  EXPECT_GT(max_abs(a.g), 1e-5) << what;
  EXPECT_GT(max_abs(a.u), 1e-6) << what;
  EXPECT_LE(eg, tol) << what << ": populations";
  EXPECT_LE(er, tol) << what << ": density";
  EXPECT_LE(eu, tol) << what << ": velocity";
  // Forces and torques relative to the largest force on any object.
  double fmax = 0, tmax = 0, ef = 0, et = 0;
  for (std::size_t o = 0; o < a.forces.size(); ++o)
    for (int k = 0; k < 3; ++k) {
      fmax = std::max(fmax, std::abs(a.forces[o].force[k]));
      tmax = std::max(tmax, std::abs(a.forces[o].torque[k]));
      ef = std::max(ef, std::abs(a.forces[o].force[k] - b.forces[o].force[k]));
      et = std::max(et, std::abs(a.forces[o].torque[k] - b.forces[o].torque[k]));
    }
  EXPECT_GT(fmax, 0) << what;
  EXPECT_LE(ef, tol * fmax) << what << ": forces (largest " << fmax << ")";
  EXPECT_LE(et, tol * tmax) << what << ": torques (largest " << tmax << ")";
  std::printf("%-48s |dg| %.1e  |drho| %.1e  |du| %.1e  |dF|/F %.1e\n", what.c_str(), eg, er, eu, ef / fmax);
}

// The stream-store choice is by lattice size (solver.cpp); force it both ways here.
struct StreamStores {
  explicit StreamStores(const char* v) { setenv("QS_LBM_STREAM_STORES", v, 1); }
  ~StreamStores() { unsetenv("QS_LBM_STREAM_STORES"); }
};

}  // namespace

TEST(Kernel, SimdEqualsReferenceDouble) {
  for (Face z : {Face::pressure, Face::periodic}) {
    Topology t(packing(z));
    ASSERT_GT(t.links().size(), 500u);
    ASSERT_NE(t.size() % 16, 0u);
    const bool pres = z == Face::pressure;
    for (const char* coll : {"bgk", "trt", "mrt"})
      for (const char* solid : {"bouzidi", "halfway_bounce_back"})
        for (const char* pb : {"zou_he", "regularized"}) {
          if (!pres && std::string(pb) == "regularized") continue;
          const SchemeChoice sc{coll, solid, pb, "double"};
          const State ref = run(t, sc, "reference", pres);
          for (const char* nt : {"0", "1"}) {
            StreamStores st(nt);
            expect_same(ref, run(t, sc, "simd", pres), 1e-13,
                        std::string(coll) + " " + solid + " " + (pres ? pb : "periodic") + " nt " + nt);
          }
        }
  }
}

TEST(Kernel, SimdEqualsReferenceFloat) {
  Topology t(packing(Face::pressure));
  for (const char* solid : {"bouzidi", "halfway_bounce_back"}) {
    const SchemeChoice sc{"trt", solid, "zou_he", "float"};
    StreamStores st("1");
    expect_same(run(t, sc, "reference", true), run(t, sc, "simd", true), 1e-6, std::string("float trt ") + solid);
  }
}

// The default is the simd kernel; an unknown name is refused.
TEST(Kernel, Choice) {
  Topology t(packing(Face::periodic));
  EXPECT_THROW(make_solver(t, {"bgk", "halfway_bounce_back", "zou_he", "double", "fast"}, {}), std::invalid_argument);
  EXPECT_NO_THROW(make_solver(t, {"bgk", "halfway_bounce_back", "zou_he", "double", "reference"}, {}));
}

// The pull plan decodes to nbr lane by lane: one run, two runs (offset within int16), indices;
// link lanes flagged. The wide lattice makes a group straddle two z layers, whose z pulls are a
// whole layer (60 000 nodes) apart: beyond int16, so indices.
TEST(Kernel, PullPlanDecodesToNbr) {
  for (int wide = 0; wide < 2; ++wide) {
    DomainSpec d = packing(Face::pressure);
    if (wide) {
      d = DomainSpec{};
      d.nx = 300;
      d.ny = 201;
      d.nz = 3;
      d.solid.assign(std::size_t(d.nx) * d.ny * d.nz, -1);
      for (std::size_t c = 0; c < d.solid.size(); c += 7) d.solid[c] = 0;
      d.n_objects = 1;
    }
    const Topology t(d);
    const std::size_t G = Topology::kGroup, S = t.stride();
    std::size_t runs2 = 0, pooled = 0, linked = 0;
    for (std::size_t g = 0; g < t.size() / G; ++g)
      for (int q = 1; q < 19; ++q) {
        const std::size_t p = g * 18 + std::size_t(q - 1);
        const int32_t code = t.group_plan()[2 * p];
        const uint32_t aux = uint32_t(t.group_plan()[2 * p + 1]);
        const int32_t off = int32_t(int16_t(uint16_t(aux >> 16)));
        runs2 += (aux >> 8 & 0xFFu) != 0;
        pooled += code < 0;
        for (std::size_t l = 0; l < G; ++l) {
          const std::size_t n = G * g + l;
          const int32_t want = t.nbr()[std::size_t(q) * S + n];
          if (aux >> l & 1u) {
            EXPECT_LT(want, 0) << "node " << n << " q " << q;
            ++linked;
            continue;
          }
          const int64_t got = code >= 0 ? int64_t(code) + int64_t(l) + ((aux >> (8 + l) & 1u) ? off : 0)
                                        : int64_t(t.group_pool()[G * std::size_t(-code - 1) + l]);
          ASSERT_EQ(got, want) << "node " << n << " q " << q << " code " << code << " aux " << aux;
        }
      }
    EXPECT_GT(runs2, 0u);
    EXPECT_GT(pooled, 0u);
    EXPECT_GT(linked, 0u);
  }
}

// A lattice with fewer nodes than one block runs on the reference path alone.
TEST(Kernel, TinyLattice) {
  DomainSpec d;
  d.nx = 3;
  d.ny = 2;
  d.nz = 1;
  Topology t(d);
  State a, b;
  for (const char* k : {"reference", "simd"}) {
    auto s = make_solver(t, {"trt", "halfway_bounce_back", "zou_he", "double", k}, {});
    s->set_body_force({1e-5, 0, 0});
    s->step(10);
    (std::string(k) == "simd" ? b : a).g.clear();
    s->populations(std::string(k) == "simd" ? b.g : a.g);
  }
  EXPECT_EQ(a.g, b.g);
}
