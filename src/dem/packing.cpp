#include "dem/packing.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace qs::dem {
namespace {
// Volume of a sphere of radius r (centre at 0) below the plane z = t.
double below(double r, double t) {
  t = std::clamp(t, -r, r);
  return std::numbers::pi * (r * r * t - t * t * t / 3.0 + 2.0 * r * r * r / 3.0);
}
}  // namespace

double solid_volume_between(const Grains& g, double z_lo, double z_hi) {
  double v = 0.0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const double r = 0.5 * g.d[i];
    v += below(r, z_hi - g.x[i].z()) - below(r, z_lo - g.x[i].z());
  }
  return v;
}

PackingMetrics measure_packing(const Simulation& sim) {
  const Grains& g = sim.grains();
  const double area = sim.box().lx * sim.box().ly;
  const double dmax = *std::max_element(g.d.begin(), g.d.end());
  PackingMetrics m;
  m.height = sim.top();
  double sum = 0.0;
  int count = 0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const double top = g.x[i].z() + 0.5 * g.d[i];
    if (top >= m.height - dmax) {
      sum += top;
      ++count;
    }
  }
  m.surface = sum / count;
  m.band_lo = dmax;
  m.band_hi = m.surface - dmax;
  m.band_rule = "z from d_max above the floor to d_max below the free surface (the mean top of the grains whose "
                "top lies within d_max of the highest)";
  if (!(m.band_hi > m.band_lo + 0.5 * dmax)) {
    m.band_lo = 0.0;
    m.band_hi = m.surface;
    m.band_rule = "sample thinner than 2.5 d_max: the whole of [0, free surface]";
  }
  m.porosity = 1.0 - solid_volume_between(g, m.band_lo, m.band_hi) / (area * (m.band_hi - m.band_lo));
  m.porosity_whole = 1.0 - solid_volume_between(g, 0.0, m.surface) / (area * m.surface);

  std::vector<int> z(g.size(), 0);
  for (const auto& c : sim.contacts()) {
    ++z[c.i];
    if (c.j >= 0) {
      ++z[c.j];
      ++m.grain_contacts;
    } else {
      ++m.floor_contacts;
    }
  }
  m.coordination = 2.0 * static_cast<double>(m.grain_contacts) / static_cast<double>(g.size());
  std::size_t ends = 0;
  for (const auto& c : sim.contacts()) {
    if (c.j < 0) continue;
    ends += static_cast<std::size_t>(z[c.i] >= 2) + static_cast<std::size_t>(z[c.j] >= 2);
  }
  for (int k : z) m.rattlers += static_cast<std::size_t>(k < 2);
  const std::size_t active = g.size() - m.rattlers;
  m.coordination_mechanical = active > 0 ? static_cast<double>(ends) / static_cast<double>(active) : 0.0;
  return m;
}

std::optional<Overlap> deepest_overlap(const Grains& g, const Box& box) {
  std::optional<Overlap> worst;
  const std::size_t n = g.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      Vec3 r = g.x[j] - g.x[i];
      r[0] -= box.lx * std::round(r[0] / box.lx);  // nearest periodic image
      r[1] -= box.ly * std::round(r[1] / box.ly);
      const double reach = 0.5 * (g.d[i] + g.d[j]);
      const double r2 = r.squaredNorm();
      if (r2 >= reach * reach) continue;
      const double depth = reach - std::sqrt(r2);
      const double fraction = depth / std::min(g.d[i], g.d[j]);
      if (!worst || fraction > worst->fraction) worst = Overlap{i, j, depth, fraction};
    }
  return worst;
}

}  // namespace qs::dem
