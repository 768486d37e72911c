#pragma once
#include <string_view>

namespace qs::lbm {

// The physics card every scheme carries; `quicksand schemes` prints it.
struct SchemeInfo {
  std::string_view kind;       // collision | solid_boundary | pressure_boundary
  std::string_view name;       // the scene value
  std::string_view summary;    // the equation, in one line
  std::string_view reference;  // with DOI
  std::string_view order;      // claimed order of accuracy
  std::string_view caveats;
};

// Parameters a collision operator may use (lattice units).
struct CollisionParams {
  double tau = 1.0;
  double magic = 3.0 / 16.0;  // TRT Lambda = (tau+ - 1/2)(tau- - 1/2)
  double bulk_tau = 1.0;      // MRT: relaxation time of the bulk-viscosity (energy) moment
};

}  // namespace qs::lbm
