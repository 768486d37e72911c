#pragma once
// The mutation suite's schemes: test-only copies of shipped schemes, each with one planted defect
// of the kind a reviewer would expect in a new scheme (tests/mutants/mutants.toml lists what each
// should be caught by). Registered through the QS_EXTRA_SCHEMES hook under mut_* names in
// quicksand_extra_scheme only; the shipped solver never sees them.
#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "lbm/boundary/zou_he.hpp"
#include "lbm/collision/bgk.hpp"
#include "lbm/collision/trt.hpp"
#include "lbm/d3q19.hpp"
#include "lbm/equilibrium.hpp"
#include "lbm/scheme_info.hpp"
#include "lbm/topology.hpp"

namespace qs::lbm::mutants {

enum class BouzidiDefect { one_minus_q, q_plus_tenth, near_node };

// Bouzidi, Firdaouss & Lallemand (2001) as in lbm/boundary/bouzidi.hpp, with one defect.
template <BouzidiDefect D, class Real>
QS_LBM_KERNEL Real bouzidi_with(const Real* A, std::size_t N, const int32_t* nbr, std::size_t n, int q, const Link& l) {
  const int i = d3q19::opp[q];
  const Real fi = A[std::size_t(i) * N + n];
  Real qw = Real(l.qw);
  if constexpr (D == BouzidiDefect::one_minus_q) qw = std::max(Real(1e-6), Real(1) - qw);  // the distance from the solid side
  if constexpr (D == BouzidiDefect::q_plus_tenth) qw = std::min(Real(1), qw + Real(0.1));  // a wall offset by 0.1 spacing
  if (qw < Real(0.5)) {
    int32_t behind = nbr[std::size_t(i) * N + n];
    if constexpr (D == BouzidiDefect::near_node) behind = int32_t(n);  // the node itself instead of x - c_i
    if (behind < 0) return fi;
    return Real(2) * qw * fi + (Real(1) - Real(2) * qw) * A[std::size_t(i) * N + std::size_t(behind)];
  }
  return fi / (Real(2) * qw) + (Real(2) * qw - Real(1)) / (Real(2) * qw) * A[std::size_t(q) * N + n];
}

#define QS_MUTANT_BOUZIDI(Type, defect, name, what)                                                              \
  struct Type {                                                                                                   \
    static constexpr SchemeInfo info{"solid_boundary", name, what, "mutant of bouzidi (tests/mutants)",          \
                                     "2 (curved walls)", "planted defect: " what, 2, true, true, false, 1.0};     \
    template <class Real>                                                                                         \
    QS_LBM_KERNEL static Real incoming(const Real* A, std::size_t N, const int32_t* nbr, std::size_t n, int q,   \
                                       const Link& l) {                                                           \
      return bouzidi_with<defect, Real>(A, N, nbr, n, q, l);                                                      \
    }                                                                                                             \
  };
QS_MUTANT_BOUZIDI(BouzidiOneMinusQ, BouzidiDefect::one_minus_q, "mut_bouzidi_one_minus_q", "wall distance used as 1 - q")
QS_MUTANT_BOUZIDI(BouzidiQPlusTenth, BouzidiDefect::q_plus_tenth, "mut_bouzidi_q_plus_tenth", "wall distance q + 0.1")
QS_MUTANT_BOUZIDI(BouzidiNearNode, BouzidiDefect::near_node, "mut_bouzidi_near_node",
                  "q < 1/2 interpolates with the node itself, not the one behind it")
#undef QS_MUTANT_BOUZIDI

// TRT with the magic parameter 7 % off (Lambda 0.2006 for 3/16): the halfway wall no longer
// exactly halfway.
struct TrtMagicOff : collision::Trt {
  static constexpr SchemeInfo info{"collision", "mut_trt_magic", "TRT, Lambda x 1.07", "mutant of trt (tests/mutants)",
                                   "2", "planted defect: Lambda 7 % off", 2, false, false, true, 1.0};
  explicit TrtMagicOff(const CollisionParams& p) : Trt(p) { omega_m = 1.0 / (1.07 * p.magic / (p.tau - 0.5) + 0.5); }
};

// A copy of collision::Trt::collide with two places a defect can be planted: the equilibrium
// (Feq) and the relaxation factor of the forcing's odd part (kOddForceWithEvenRate).
template <class Real>
QS_LBM_KERNEL Real feq_exact(int q, Real drho, const Real u[3], Real usq) {
  return feq_shifted<Real>(q, drho, u, usq);
}
// The equilibrium with 90 % of its quadratic (momentum-flux) part: the convective term 10 % weak.
template <class Real>
QS_LBM_KERNEL Real feq_weak(int q, Real drho, const Real u[3], Real usq) {
  using namespace d3q19;
  const Real cu = Real(c[q][0]) * u[0] + Real(c[q][1]) * u[1] + Real(c[q][2]) * u[2];
  const Real rho = Real(1) + drho;
  return Real(w[q]) * (drho + rho * (Real(3) * cu + Real(0.9) * (Real(4.5) * cu * cu - Real(1.5) * usq)));
}
template <bool kWeakInertia, bool kOddForceWithEvenRate>
struct TrtCopy {
  double omega_p, omega_m;
  explicit TrtCopy(const CollisionParams& p) : omega_p(1.0 / p.tau), omega_m(1.0 / (p.magic / (p.tau - 0.5) + 0.5)) {}
  template <class Real>
  QS_LBM_KERNEL static Real feq(int q, Real drho, const Real u[3], Real usq) {
    if constexpr (kWeakInertia) return feq_weak<Real>(q, drho, u, usq);
    else return feq_exact<Real>(q, drho, u, usq);
  }
  template <class Real, bool kForce>
  QS_LBM_KERNEL void collide(Real* f, Real drho, const Real u[3], const Real F[3]) const {
    using namespace d3q19;
    const Real op = Real(omega_p), om = Real(omega_m);
    const Real usq = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
    {
      f[0] += op * (feq<Real>(0, drho, u, usq) - f[0]);
      if constexpr (kForce) {
        Real odd, even;
        guo_parts<Real>(0, u, F, odd, even);
        f[0] += (Real(1) - Real(0.5) * op) * even;
      }
    }
    QS_LBM_UNROLL
    for (int q = 1; q < Q; q += 2) {
      const int r = q + 1;
      const Real eq_q = feq<Real>(q, drho, u, usq), eq_r = feq<Real>(r, drho, u, usq);
      const Real fp = Real(0.5) * (f[q] + f[r]), fm = Real(0.5) * (f[q] - f[r]);
      const Real ep = Real(0.5) * (eq_q + eq_r), em = Real(0.5) * (eq_q - eq_r);
      Real dp = op * (ep - fp), dm = om * (em - fm);
      if constexpr (kForce) {
        Real odd, even;
        guo_parts<Real>(q, u, F, odd, even);
        dp += (Real(1) - Real(0.5) * op) * even;
        dm += (Real(1) - Real(0.5) * (kOddForceWithEvenRate ? op : om)) * odd;
      }
      f[q] += dp + dm;
      f[r] += dp - dm;
    }
  }
};

// TRT whose odd (momentum-carrying) forcing part relaxes with omega+ instead of omega-: the
// wrong relaxation factor on the forcing term.
struct TrtForceFactor : TrtCopy<false, true> {
  static constexpr SchemeInfo info{"collision", "mut_trt_force", "TRT, odd Guo part x (1 - omega+/2)",
                                   "mutant of trt (tests/mutants)", "2",
                                   "planted defect: forcing's odd part with the even rate", 2, false, false, true, 1.0};
  using TrtCopy::TrtCopy;
};

// TRT whose equilibrium carries 90 % of its quadratic part. Creeping flow is unchanged (u^2 terms
// ~1e-4 of the linear ones there); only a finite-Reynolds gate can see it.
struct TrtWeakInertia : TrtCopy<true, false> {
  static constexpr SchemeInfo info{"collision", "mut_trt_weak_inertia", "TRT, equilibrium's u^2 part x 0.9",
                                   "mutant of trt (tests/mutants)", "2",
                                   "planted defect: the convective term 10 % weak", 2, false, false, true, 1.0};
  using TrtCopy::TrtCopy;
};

// BGK with the Guo forcing prefactor (1 - 1/(2 tau)) left out.
struct BgkForceFactor : collision::Bgk {
  static constexpr SchemeInfo info{"collision", "mut_bgk_force", "BGK, Guo term without (1 - 1/(2 tau))",
                                   "mutant of bgk (tests/mutants)", "2", "planted defect: forcing prefactor 1", 2};
  explicit BgkForceFactor(const CollisionParams& p) : Bgk(p) {}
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
        f[q] += odd + even;  // the defect: no (1 - om/2)
      }
    }
  }
};

// Zou-He with the sign of the x transverse correction flipped on the inlet face.
struct ZouHeTransverseSign {
  static constexpr SchemeInfo info{"pressure_boundary", "mut_zou_he_sign", "Zou-He, inlet Nx correction sign flipped",
                                   "mutant of zou_he (tests/mutants)", "2", "planted defect: transverse sign", 2};
  template <class Real>
  QS_LBM_KERNEL static void complete(Real* f, Real drho, int side) {
    if (side == 1) return boundary::ZouHe::complete(f, drho, side);
    const Real K0 = f[0] + f[1] + f[2] + f[3] + f[4] + f[7] + f[8] + f[13] + f[14];
    const Real Nx = Real(0.5) * (f[1] - f[2] + f[7] - f[8] + f[13] - f[14]);
    const Real Ny = Real(0.5) * (f[3] - f[4] + f[7] - f[8] - f[13] + f[14]);
    const Real third = Real(1) / Real(3), sixth = Real(1) / Real(6);
    const Real j = drho - (K0 + Real(2) * (f[6] + f[10] + f[12] + f[15] + f[17]));
    f[5] = f[6] + j * third;
    f[9] = f[10] + j * sixth + Nx;  // the defect: + Nx for - Nx
    f[16] = f[15] + j * sixth - Nx;
    f[11] = f[12] + j * sixth - Ny;
    f[18] = f[17] + j * sixth + Ny;
  }
};

}  // namespace qs::lbm::mutants

namespace qs::lbm {
struct ExtraSchemes : NoExtraSchemes {
  using collisions = TypeList<mutants::TrtMagicOff, mutants::TrtForceFactor, mutants::TrtWeakInertia, mutants::BgkForceFactor>;
  using solid_boundaries = TypeList<mutants::BouzidiOneMinusQ, mutants::BouzidiQPlusTenth, mutants::BouzidiNearNode>;
  using pressure_boundaries = TypeList<mutants::ZouHeTransverseSign>;
};
}  // namespace qs::lbm
