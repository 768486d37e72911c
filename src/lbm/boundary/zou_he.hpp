#pragma once
// Zou & He (1997) pressure (density) boundary on z faces of D3Q19, with the transverse momentum
// corrections of Hecht & Harting (2010) and u_x = u_y = 0 on the face. The unknown populations
// (those entering from outside) are set so that rho, rho u_x, rho u_y, rho u_z at the node take
// their prescribed values; u_z follows from the knowns.
// Zou & He, Phys. Fluids 9:1591 (1997), doi:10.1063/1.869307; Hecht & Harting, J. Stat. Mech.
// P01018 (2010), doi:10.1088/1742-5468/2010/01/P01018. Formulas: docs/reference/literature.md.
// On shifted populations g = f - w (equilibrium.hpp): each unknown is set from its opposite, of
// the same weight, so the formulas read the same in g; only the density sum takes the weights'
// share, K0 + 2 out = 1 + (K0_g + 2 out_g), so rho u_z = +-(drho - K0_g - 2 out_g) exactly.
#include "lbm/scheme_info.hpp"

namespace qs::lbm::boundary {

struct ZouHe {
  static constexpr SchemeInfo info{"pressure_boundary", "zou_he",
                                   "unknown f_i = f_opp + rho (c_i.u)/w-scaled - transverse corrections; rho imposed",
                                   "Zou & He 1997, doi:10.1063/1.869307; Hecht & Harting 2010, doi:10.1088/1742-5468/2010/01/P01018",
                                   "2", "face nodes must be fluid; u_x = u_y = 0 imposed on the face", /*claimed_order=*/2};
  // side 0: z-min face (unknowns have c_z = +1), side 1: z-max face (c_z = -1). f: shifted
  // populations; drho: the imposed density minus rho0 = 1.
  template <class Real>
  QS_LBM_KERNEL static void complete(Real* f, Real drho, int side) {
    const Real K0 = f[0] + f[1] + f[2] + f[3] + f[4] + f[7] + f[8] + f[13] + f[14];
    const Real Nx = Real(0.5) * (f[1] - f[2] + f[7] - f[8] + f[13] - f[14]);
    const Real Ny = Real(0.5) * (f[3] - f[4] + f[7] - f[8] - f[13] + f[14]);
    const Real third = Real(1) / Real(3), sixth = Real(1) / Real(6);
    if (side == 0) {
      const Real j = drho - (K0 + Real(2) * (f[6] + f[10] + f[12] + f[15] + f[17]));  // rho u_z
      f[5] = f[6] + j * third;
      f[9] = f[10] + j * sixth - Nx;
      f[16] = f[15] + j * sixth + Nx;
      f[11] = f[12] + j * sixth - Ny;
      f[18] = f[17] + j * sixth + Ny;
    } else {
      const Real j = (K0 + Real(2) * (f[5] + f[9] + f[11] + f[16] + f[18])) - drho;  // rho u_z
      f[6] = f[5] - j * third;
      f[10] = f[9] - j * sixth + Nx;
      f[15] = f[16] - j * sixth - Nx;
      f[12] = f[11] - j * sixth + Ny;
      f[17] = f[18] - j * sixth - Ny;
    }
  }
};

}  // namespace qs::lbm::boundary
