#pragma once
// The scheme registry. Adding a scheme = its one header in collision/ or boundary/ plus one
// entry in the matching list below; the solver factory, `quicksand schemes`, the scene check and
// the validation matrix all read these lists.
#include <string>
#include <vector>

#include "lbm/boundary/regularized.hpp"
#include "lbm/boundary/bouzidi.hpp"
#include "lbm/boundary/halfway_bounce_back.hpp"
#include "lbm/boundary/zou_he.hpp"
#include "lbm/collision/bgk.hpp"
#include "lbm/collision/mrt.hpp"
#include "lbm/collision/trt.hpp"
#include "lbm/scheme_info.hpp"

namespace qs::lbm {

template <class... T>
struct TypeList {};

using Collisions = TypeList<collision::Bgk, collision::Trt, collision::Mrt>;
using SolidBoundaries = TypeList<boundary::HalfwayBounceBack, boundary::Bouzidi>;
using PressureBoundaries = TypeList<boundary::ZouHe, boundary::Regularized>;

template <class... T>
std::vector<SchemeInfo> infos(TypeList<T...>) {
  return {T::info...};
}
inline std::vector<std::string> names(const std::vector<SchemeInfo>& v) {
  std::vector<std::string> out;
  for (const auto& i : v) out.emplace_back(i.name);
  return out;
}
inline std::vector<SchemeInfo> all_schemes() {
  auto a = infos(Collisions{});
  auto b = infos(SolidBoundaries{});
  auto c = infos(PressureBoundaries{});
  a.insert(a.end(), b.begin(), b.end());
  a.insert(a.end(), c.begin(), c.end());
  return a;
}

}  // namespace qs::lbm
