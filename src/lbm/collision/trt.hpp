#pragma once
// Two-relaxation-time: the parts of f even and odd in c relax with omega+ = 1/tau and omega-,
// chosen from the magic parameter Lambda = (1/omega+ - 1/2)(1/omega- - 1/2).
// Ginzburg, Verhaeghe & d'Humieres (2008), doi:10.4208/cicp.2008.v3.p427; Ginzburg & Adler
// (1994), doi:10.1051/jp2:1994123. Second order; with Lambda = 3/16 the halfway bounce-back wall
// of a plane channel sits exactly midway for every tau, so steady results are viscosity-free.
#include "lbm/d3q19.hpp"
#include "lbm/equilibrium.hpp"
#include "lbm/scheme_info.hpp"

namespace qs::lbm::collision {

struct Trt {
  static constexpr SchemeInfo info{"collision", "trt",
                                   "f+/- relax with omega+ = 1/tau, omega- from Lambda (default 3/16); Guo forcing split by parity",
                                   "Ginzburg, Verhaeghe & d'Humieres 2008, doi:10.4208/cicp.2008.v3.p427",
                                   "2; wall exactly halfway for axis-parallel walls at Lambda = 3/16",
                                   "curved (staircase) walls remain first-order in their location",
                                   /*claimed_order=*/2, /*needs_wall_distance=*/false, /*needs_second_node=*/false,
                                   /*tau_free_steady=*/true};
  double omega_p, omega_m;
  explicit Trt(const CollisionParams& p)
      : omega_p(1.0 / p.tau), omega_m(1.0 / (p.magic / (p.tau - 0.5) + 0.5)) {}

  // f: shifted populations f - w (equilibrium.hpp), drho = rho - 1; u includes the half force.
  template <class Real, bool kForce>
  QS_LBM_KERNEL void collide(Real* f, Real drho, const Real u[3], const Real F[3]) const {
    using namespace d3q19;
    const Real op = Real(omega_p), om = Real(omega_m);
    const Real usq = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
    {
      const Real e0 = feq_shifted<Real>(0, drho, u, usq);
      f[0] += op * (e0 - f[0]);
      if constexpr (kForce) {
        Real odd, even;
        guo_parts<Real>(0, u, F, odd, even);
        f[0] += (Real(1) - Real(0.5) * op) * even;
      }
    }
    QS_LBM_UNROLL
    for (int q = 1; q < Q; q += 2) {
      const int r = q + 1;  // opposite of q in ordering A
      const Real eq_q = feq_shifted<Real>(q, drho, u, usq), eq_r = feq_shifted<Real>(r, drho, u, usq);
      const Real fp = Real(0.5) * (f[q] + f[r]), fm = Real(0.5) * (f[q] - f[r]);
      const Real ep = Real(0.5) * (eq_q + eq_r), em = Real(0.5) * (eq_q - eq_r);
      Real dp = op * (ep - fp), dm = om * (em - fm);
      if constexpr (kForce) {
        Real odd, even;
        guo_parts<Real>(q, u, F, odd, even);
        dp += (Real(1) - Real(0.5) * op) * even;
        dm += (Real(1) - Real(0.5) * om) * odd;
      }
      f[q] += dp + dm;
      f[r] += dp - dm;
    }
  }
};

}  // namespace qs::lbm::collision
