#pragma once
// The scheme registry. Adding a scheme = its one header in collision/ or boundary/ plus one
// entry in the matching list below; the solver factory, `quicksand schemes`, the scene check and
// the validation matrix all read these lists.
//
// A scheme kept outside src/ (a test's, an experiment's) needs no edit here: configure with
// cmake -DQS_EXTRA_SCHEMES=path/to/file.hpp (a ;-list for several); each file defines
// qs::lbm::ExtraSchemes (derive from NoExtraSchemes, override the lists it adds to) and its types
// are appended to the lists below (cmake/extra_schemes.cmake joins several files). The registry
// is compiled in solver.cpp (lbm/registry.hpp): the rest of the code asks it for traits.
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

template <class A, class B>
struct Concat;
template <class... A, class... B>
struct Concat<TypeList<A...>, TypeList<B...>> {
  using type = TypeList<A..., B...>;
};

struct NoExtraSchemes {
  using collisions = TypeList<>;
  using solid_boundaries = TypeList<>;
  using pressure_boundaries = TypeList<>;
};

}  // namespace qs::lbm

#if defined(QS_TEST_SCHEMES_HEADER)  // the tests' quicksand_extra_scheme (tests/unit/lbm/CMakeLists.txt)
#include QS_TEST_SCHEMES_HEADER
#elif defined(QS_EXTRA_SCHEMES)
#include QS_EXTRA_SCHEMES
#else
namespace qs::lbm {
using ExtraSchemes = NoExtraSchemes;
}
#endif

namespace qs::lbm {

using Collisions =
    Concat<TypeList<collision::Bgk, collision::Trt, collision::Mrt>, ExtraSchemes::collisions>::type;
using SolidBoundaries =
    Concat<TypeList<boundary::HalfwayBounceBack, boundary::Bouzidi>, ExtraSchemes::solid_boundaries>::type;
using PressureBoundaries =
    Concat<TypeList<boundary::ZouHe, boundary::Regularized>, ExtraSchemes::pressure_boundaries>::type;

template <class... T>
std::vector<SchemeInfo> infos(TypeList<T...>) {
  return {T::info...};
}
inline std::vector<std::string> names(const std::vector<SchemeInfo>& v) {
  std::vector<std::string> out;
  for (const auto& i : v) out.emplace_back(i.name);
  return out;
}
// The cards of three lists, collisions first, then solid and pressure boundaries.
template <class C, class S, class P>
std::vector<SchemeInfo> infos_of() {
  auto a = infos(C{});
  auto b = infos(S{});
  auto c = infos(P{});
  a.insert(a.end(), b.begin(), b.end());
  a.insert(a.end(), c.begin(), c.end());
  return a;
}
inline std::vector<SchemeInfo> all_schemes() { return infos_of<Collisions, SolidBoundaries, PressureBoundaries>(); }

}  // namespace qs::lbm
