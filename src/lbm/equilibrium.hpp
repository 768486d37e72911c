#pragma once
// Second-order D3Q19 equilibrium and Guo's forcing term, shared by all collision operators.
//
// Populations are stored shifted by the rest state (population shifting): g_q = f_q - w_q rho0,
// rho0 = 1, and every scheme works on g. The moments are rho = 1 + sum g (the weights carry the
// unit mass) and j = sum g c (they carry no momentum). In creeping flow f_q - w_q is ~1e-6 of
// w_q, below float's resolution of an absolute f; as g it keeps float's full 24 bits. Anything
// affine in populations of equal weight (bounce-back, Bouzidi's interpolation, f - feq) reads
// the same in g; sums of populations of different weights (densities) need the weights' share.
// Skordos (1993), doi:10.1103/PhysRevE.48.4823; Lehmann, Krause, Amati, Sega, Harting & Gekle
// (2022), doi:10.1103/PhysRevE.106.015308 (the float error it removes).
#include "lbm/d3q19.hpp"
#include "lbm/scheme_info.hpp"

namespace qs::lbm {

// f^eq_q - w_q at density 1 + drho: w_q [drho + rho (3 c.u + 4.5 (c.u)^2 - 1.5 u.u)].
template <class Real>
QS_LBM_KERNEL Real feq_shifted(int q, Real drho, const Real u[3], Real usq) {
  using namespace d3q19;
  const Real cu = Real(c[q][0]) * u[0] + Real(c[q][1]) * u[1] + Real(c[q][2]) * u[2];
  const Real rho = Real(1) + drho;
  return Real(w[q]) * (drho + rho * (Real(3) * cu + Real(4.5) * cu * cu - Real(1.5) * usq));
}

// Guo, Zheng & Shi (2002), doi:10.1103/PhysRevE.65.046308, split into the part odd in c
// (3 c.F) and the part even in c (9 (c.u)(c.F) - 3 u.F), each weighted by w_q.
template <class Real>
QS_LBM_KERNEL void guo_parts(int q, const Real u[3], const Real F[3], Real& odd, Real& even) {
  using namespace d3q19;
  const Real cu = Real(c[q][0]) * u[0] + Real(c[q][1]) * u[1] + Real(c[q][2]) * u[2];
  const Real cF = Real(c[q][0]) * F[0] + Real(c[q][1]) * F[1] + Real(c[q][2]) * F[2];
  const Real uF = u[0] * F[0] + u[1] * F[1] + u[2] * F[2];
  odd = Real(w[q]) * Real(3) * cF;
  even = Real(w[q]) * (Real(9) * cu * cF - Real(3) * uF);
}

}  // namespace qs::lbm
