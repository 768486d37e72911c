#pragma once
// The contact laws' registry: a law is one header in schemes/ with its card (kName, the scene's
// contact.scheme; kTangentialHistory, whether it carries state from step to step; check(), its
// parameters; kKeys, the [contact] keys only it reads, which the scene reader reads for it alone;
// force(), the contact force from ContactKinematics) and one entry in this list.
// Nothing outside the registry tests a law's name: the contact sweep reads the card.
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "dem/contact_law.hpp"
#include "dem/schemes/linear_dashpot_coulomb.hpp"
#include "dem/schemes/spring_dashpot_coulomb.hpp"

namespace qs::dem {

template <class... L>
struct LawList {};
using ContactLaws = LawList<LinearDashpotCoulomb, SpringDashpotCoulomb>;

// Calls f(static_cast<Law*>(nullptr)) for the law named; false when none is.
template <class F, class... L>
bool with_contact_law(LawList<L...>, std::string_view name, F&& f) {
  return ((L::kName == name ? (f(static_cast<L*>(nullptr)), true) : false) || ...);
}
template <class F>
bool with_contact_law(std::string_view name, F&& f) {
  return with_contact_law(ContactLaws{}, name, std::forward<F>(f));
}

// The names, in the registry's order (the order listed to users).
template <class... L>
std::vector<std::string> contact_law_names(LawList<L...>) {
  return {std::string(L::kName)...};
}
inline std::vector<std::string> contact_law_names() { return contact_law_names(ContactLaws{}); }

// Each law's name and the [contact] keys only it reads (its kKeys), in the registry's order.
struct ContactLawKeys {
  std::string name;
  std::vector<std::string> keys;
};
template <class... L>
std::vector<ContactLawKeys> contact_law_keys(LawList<L...>) {
  return {ContactLawKeys{L::kName, std::vector<std::string>(L::kKeys.begin(), L::kKeys.end())}...};
}
inline std::vector<ContactLawKeys> contact_law_keys() { return contact_law_keys(ContactLaws{}); }

// Throws std::invalid_argument for an unknown name (listing the known ones) or the law's own
// parameters out of range.
inline void check_contact_law(const ContactLaw& law) {
  if (with_contact_law(law.scheme, [&](auto* l) { std::remove_pointer_t<decltype(l)>::check(law); })) return;
  std::string valid;
  for (const auto& n : contact_law_names()) valid += (valid.empty() ? "" : ", ") + n;
  throw std::invalid_argument("dem: unknown contact scheme '" + law.scheme + "' (one of: " + valid + ")");
}

}  // namespace qs::dem
