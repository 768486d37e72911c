// qs::Units, the one SI <-> lattice converter: dt from the viscosity, every conversion the
// inverse of its pair, the dimensions consistent, and bad input refused.
#include <cmath>
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/units.hpp"

namespace {

const qs::Units kU = qs::Units::from_dx_tau(5e-5, 0.8, 1e-6, 1000.0);

TEST(Units, TimeStepFollowsFromTheViscosity) {
  // nu = c_s^2 (tau - 1/2) dx^2 / dt, c_s^2 = 1/3.
  EXPECT_NEAR(kU.dt(), (0.8 - 0.5) / 3 * 5e-5 * 5e-5 / 1e-6, 1e-18);
  EXPECT_NEAR(kU.nu_lu() * kU.dx() * kU.dx() / kU.dt(), 1e-6, 1e-18);
}

TEST(Units, EachConversionInvertsItsPair) {
  EXPECT_NEAR(kU.length_to_si(kU.length_to_lu(3.7e-4)), 3.7e-4, 1e-18);
  EXPECT_NEAR(kU.velocity_to_si(kU.velocity_to_lu(2.5e-3)), 2.5e-3, 1e-17);
  EXPECT_NEAR(kU.pressure_to_si(kU.pressure_to_lu(0.0096)), 0.0096, 1e-16);
  EXPECT_NEAR(kU.force_density_to_si(kU.force_density_to_lu(1.7)), 1.7, 1e-14);
}

TEST(Units, DimensionsAreConsistent) {
  // A pressure gradient is a force density (Pa/m = N/m^3); a force is a pressure times an area.
  const double G_lu = 1e-6;
  EXPECT_NEAR(kU.force_density_to_si(G_lu), kU.pressure_to_si(G_lu) / kU.dx(), 1e-12 * kU.force_density_to_si(G_lu));
  EXPECT_NEAR(kU.force_unit(), kU.pressure_unit() * kU.dx() * kU.dx(), 1e-12 * kU.force_unit());
  EXPECT_NEAR(kU.torque_to_si(1.0), kU.force_unit() * kU.dx(), 1e-12 * kU.torque_to_si(1.0));
}

TEST(Units, BadInputIsRefused) {
  EXPECT_THROW(qs::Units::from_dx_tau(0, 0.8, 1e-6, 1000), qs::InputError);
  EXPECT_THROW(qs::Units::from_dx_tau(1e-5, 0.5, 1e-6, 1000), qs::InputError);  // zero lattice viscosity
  EXPECT_THROW(qs::Units::from_dx_tau(1e-5, NAN, 1e-6, 1000), qs::InputError);
  EXPECT_THROW(qs::Units::from_dx_tau(1e-5, 0.8, -1e-6, 1000), qs::InputError);
  EXPECT_THROW(qs::Units::from_dx_tau(1e-5, 0.8, 1e-6, 0), qs::InputError);
}

}  // namespace

namespace {

TEST(Units, TauForMachGivesThatMachNumber) {
  // the tau it picks, used to build the units, runs u at lattice Mach number sqrt(3) u_lu = mach
  for (double mach : {0.02, 0.1, 0.3}) {
    const double tau = qs::Units::tau_for_mach(4e-3, 5e-5, 1e-6, mach);
    const auto u = qs::Units::from_dx_tau(5e-5, tau, 1e-6, 1000.0);
    EXPECT_NEAR(std::sqrt(3.0) * u.velocity_to_lu(4e-3), mach, 1e-12 * mach) << mach;
  }
  EXPECT_THROW(qs::Units::tau_for_mach(0, 5e-5, 1e-6, 0.1), qs::InputError);
  EXPECT_THROW(qs::Units::tau_for_mach(4e-3, 5e-5, 1e-6, 0), qs::InputError);
}

}  // namespace
