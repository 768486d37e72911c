#pragma once
// kind = "packing": sample construction by deposition (the paper's section 2). Plain structs; the
// readers of [grains], [box], [contact] and [relax] are reused by the quick_condition scene.
// Defaults (used when a key is absent) are those of the paper's sample and are documented per key.
#include <cstdint>
#include <string>
#include <vector>

#include "scene/common.hpp"
#include "scene/reader.hpp"

namespace qs::scene {

struct GrainsSpec {
  long long count = 200;       // grains.count, >= 1 (required)
  double d_min = 0.4e-3;       // grains.d_min, m (required)
  double d_max = 0.8e-3;       // grains.d_max, m, > d_min (required)
  double beta_a = 2.0;         // grains.beta_a, > 0 (default 2, the paper)
  double beta_b = 2.0;         // grains.beta_b, > 0 (default 2)
  double density = 2600.0;     // grains.density, kg/m^3 (default 2600, quartz sand)
  std::uint64_t seed = 1;      // grains.seed (default 1)
  // grains.placement: "grid" (default; the paper's protocol: a dilute regular grid, 1.1 d_max
  // pitch, that rains onto the pile layer by layer) or "cloud" (random non-overlapping positions
  // in a column grains.cloud_solid_fraction full, collapsing together: YADE's makeCloud, as in
  // reference_cases/yade/packing/deposit.py). See dem/placement.hpp.
  std::string placement = "grid";
  double cloud_solid_fraction = 0.25;  // grains.cloud_solid_fraction, in (0, 0.64) ("cloud" only; deposit.py's 0.25)
};
// The accepted values of grains.placement.
const std::vector<std::string>& placement_names();
GrainsSpec read_grains(const Reader& r);

struct BoxSpec {
  double lx = 0.0, ly = 0.0;  // box.lx, box.ly, m, periodic, >= d_max (required)
};
// d_max: the largest grain; a box narrower than it is refused (naming box.lx or box.ly).
BoxSpec read_box(const Reader& r, double d_max);

struct ContactSpec {
  double normal_stiffness = 1.0e4;    // contact.normal_stiffness, N/m: overlaps ~1e-5 d under a sub-mm sample's weight
  double damping = 0.5;               // contact.damping, alpha in [0, 1): e = 0.16, settles fast
  double tangential_viscosity = 1.0;  // contact.tangential_viscosity, N s/m (eta; capped for stability, see dem/)
  double friction = 0.3;              // contact.friction, mu >= 0 (after deposition)
  double deposition_friction = 0.0;   // contact.deposition_friction, mu while depositing (0: a dense sample)
  double time_step_fraction = 0.05;   // contact.time_step_fraction, dt / t_c, in (0, 0.5]
  // contact.scheme: "paper" (default; the 2009 law, Coulomb friction regularized by the viscosity
  // above, no tangential spring: it cannot hold a static friction force) or "spring" (Cundall-Strack
  // tangential spring with dashpot and Coulomb slider, YADE's ViscElMat law; see dem/schemes/).
  std::string scheme = "paper";
  double tangential_stiffness_ratio = 2.0 / 7.0;  // contact.tangential_stiffness_ratio, k_s / k_n > 0 ("spring" only)
  double tangential_damping = 0.5;    // contact.tangential_damping, alpha_t in [0, 1) ("spring" only; default contact.damping)
};
// contact.scheme from the laws the registry knows (names.contact_laws), and the keys only the
// chosen law reads.
ContactSpec read_contact(const Reader& r, const SchemeNames& names);

struct RelaxSpec {
  double unbalanced_force_ratio = 1.0e-3;  // relax.unbalanced_force_ratio: mean unbalanced / mean contact force
  double kinetic_ratio = 1.0e-7;           // relax.kinetic_ratio: kinetic energy per grain / (m g d)
  long long max_steps = 5'000'000;         // relax.max_steps, per stage
  long long check_every = 200;             // relax.check_every, steps
};
RelaxSpec read_relax(const Reader& r);

struct PackingScene {
  std::string name;
  GrainsSpec grains;
  BoxSpec box;
  ContactSpec contact;
  GravitySpec gravity;
  SlicesSpec slices;
  RelaxSpec relax;
};
// Reads every section of a packing scene (does not call finish(): the driver does).
PackingScene read_packing_scene(const Reader& r, const SchemeNames& names);

}  // namespace qs::scene
