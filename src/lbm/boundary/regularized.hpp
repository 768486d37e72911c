#pragma once
// Regularized pressure (density) boundary on z faces of D3Q19 (Latt et al. 2008): u_z follows
// from the knowns at the imposed rho_w (as in Zou-He), u_x = u_y = 0; the unknowns get the
// non-equilibrium bounce-back f_i = feq_i + (f_opp - feq_opp) only to estimate the stress; then
// every population of the face node is rebuilt from its first two moments and that stress,
//   f_q = feq_q(rho_w, u) + w_q / (2 cs^4) (c_q c_q - cs^2 I) : Pi_neq,  Pi_neq = sum_q c c (f - feq),
// which filters the non-hydrodynamic (ghost) content that Zou-He passes on.
// Latt, Chopard, Malaspinas, Deville & Michler, Phys. Rev. E 77:056703 (2008),
// doi:10.1103/PhysRevE.77.056703 (the "regularized" scheme of their Sec. III).
// On shifted populations g = f - w (equilibrium.hpp) with the shifted equilibrium; the density
// sum takes the weights' share as in Zou-He (zou_he.hpp).
// The face density is rho_w to round-off (the regularized part carries no mass or momentum).
// (The brief's alternative, anti-bounce-back, needs the face node's own post-collision outgoing
// populations, which the complete(f, rho, side) interface does not see; its on-node variant
// does not hold the pressure: measured face density errors of 16 x the imposed drop.)
#include "lbm/d3q19.hpp"
#include "lbm/equilibrium.hpp"
#include "lbm/scheme_info.hpp"

namespace qs::lbm::boundary {

struct Regularized {
  static constexpr SchemeInfo info{"pressure_boundary", "regularized",
                                   "face node rebuilt as feq(rho_w, u) + w/(2 cs^4) Q:Pi_neq, Pi_neq from non-eq bounce-back",
                                   "Latt, Chopard, Malaspinas, Deville & Michler 2008, doi:10.1103/PhysRevE.77.056703",
                                   "2", "face nodes must be fluid; u_x = u_y = 0 imposed on the face; filters ghost modes there",
                                   /*claimed_order=*/2};
  // side 0: z-min face (unknowns have c_z = +1), side 1: z-max face (c_z = -1). f: shifted
  // populations; drho: the imposed density minus rho0 = 1.
  template <class Real>
  QS_LBM_KERNEL static void complete(Real* f, Real drho, int side) {
    using namespace d3q19;
    const int cin = side == 0 ? 1 : -1;  // c_z of the unknowns
    Real K0 = 0, out = 0;
    for (int q = 0; q < Q; ++q) {
      if (c[q][2] == 0) K0 += f[q];
      else if (c[q][2] == -cin) out += f[q];
    }
    const Real uz = Real(cin) * (drho - (K0 + Real(2) * out)) / (Real(1) + drho);
    const Real u[3] = {0, 0, uz};
    const Real usq = uz * uz;
    Real eq[Q];
    for (int q = 0; q < Q; ++q) eq[q] = feq_shifted<Real>(q, drho, u, usq);
    for (int q = 0; q < Q; ++q)
      if (c[q][2] == cin) f[q] = eq[q] + (f[opp[q]] - eq[opp[q]]);
    Real P[3][3] = {};
    for (int q = 0; q < Q; ++q) {
      const Real d = f[q] - eq[q];
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) P[a][b] += Real(c[q][a] * c[q][b]) * d;
    }
    const Real tr = P[0][0] + P[1][1] + P[2][2];
    for (int q = 0; q < Q; ++q) {
      Real qp = -tr / Real(3);
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) qp += Real(c[q][a] * c[q][b]) * P[a][b];
      f[q] = eq[q] + Real(4.5) * Real(w[q]) * qp;
    }
  }
};

}  // namespace qs::lbm::boundary
