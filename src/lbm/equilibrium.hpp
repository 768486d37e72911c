#pragma once
// Second-order D3Q19 equilibrium and Guo's forcing term, shared by all collision operators.
#include "lbm/d3q19.hpp"

namespace qs::lbm {

template <class Real>
inline Real feq(int q, Real rho, const Real u[3], Real usq) {
  using namespace d3q19;
  const Real cu = Real(c[q][0]) * u[0] + Real(c[q][1]) * u[1] + Real(c[q][2]) * u[2];
  return Real(w[q]) * rho * (Real(1) + Real(3) * cu + Real(4.5) * cu * cu - Real(1.5) * usq);
}

// Guo, Zheng & Shi (2002), doi:10.1103/PhysRevE.65.046308, split into the part odd in c
// (3 c.F) and the part even in c (9 (c.u)(c.F) - 3 u.F), each weighted by w_q.
template <class Real>
inline void guo_parts(int q, const Real u[3], const Real F[3], Real& odd, Real& even) {
  using namespace d3q19;
  const Real cu = Real(c[q][0]) * u[0] + Real(c[q][1]) * u[1] + Real(c[q][2]) * u[2];
  const Real cF = Real(c[q][0]) * F[0] + Real(c[q][1]) * F[1] + Real(c[q][2]) * F[2];
  const Real uF = u[0] * F[0] + u[1] * F[1] + u[2] * F[2];
  odd = Real(w[q]) * Real(3) * cF;
  even = Real(w[q]) * (Real(9) * cu * cF - Real(3) * uF);
}

}  // namespace qs::lbm
