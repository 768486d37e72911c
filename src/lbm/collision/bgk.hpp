#pragma once
// BGK single relaxation time.
//   f_q <- f_q - (f_q - f_q^eq)/tau + (1 - 1/(2 tau)) S_q,   S_q Guo forcing
// Bhatnagar, Gross & Krook (1954), doi:10.1103/PhysRev.94.511; Qian, d'Humieres & Lallemand (1992),
// doi:10.1209/0295-5075/17/6/001. Second order in space; the halfway bounce-back wall position
// depends on tau (slip G(16 L - 3)/(24 nu), L = (tau - 1/2)^2), so permeabilities are
// viscosity dependent.
#include "lbm/d3q19.hpp"
#include "lbm/equilibrium.hpp"
#include "lbm/scheme_info.hpp"

namespace qs::lbm::collision {

struct Bgk {
  static constexpr SchemeInfo info{"collision", "bgk", "f <- f - (f - feq)/tau + (1 - 1/(2 tau)) S_Guo",
                                   "Qian, d'Humieres & Lallemand 1992, doi:10.1209/0295-5075/17/6/001",
                                   "2 (bulk); wall location tau-dependent",
                                   "permeability depends on tau; unstable as tau -> 1/2 at high Mach",
                                   /*claimed_order=*/2};
  double omega;
  explicit Bgk(const CollisionParams& p) : omega(1.0 / p.tau) {}

  // f: shifted populations f - w (equilibrium.hpp), drho = rho - 1; u includes the half force.
  template <class Real, bool kForce>
  QS_LBM_KERNEL void collide(Real* f, Real drho, const Real u[3], const Real F[3]) const {
    const Real om = Real(omega);
    const Real usq = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
    QS_LBM_UNROLL
    for (int q = 0; q < d3q19::Q; ++q) {
      f[q] += om * (feq_shifted<Real>(q, drho, u, usq) - f[q]);
      if constexpr (kForce) {
        Real odd, even;
        guo_parts<Real>(q, u, F, odd, even);
        f[q] += (Real(1) - Real(0.5) * om) * (odd + even);
      }
    }
  }
};

}  // namespace qs::lbm::collision
