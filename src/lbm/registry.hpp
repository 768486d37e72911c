#pragma once
// The registry's facts, compiled once, in solver.cpp (the one source QS_EXTRA_SCHEMES must reach):
// what the rest of the code may ask of a scheme, by its name. Code outside lbm/schemes.hpp reads
// a scheme's traits from here and never compares its name.
#include <string_view>
#include <vector>

#include "lbm/scheme_info.hpp"

namespace qs::lbm {

// Every registered scheme: collisions, then solid boundaries, then pressure boundaries.
std::vector<SchemeInfo> registered_schemes();
// The card of the scheme registered under kind and name; std::invalid_argument otherwise.
const SchemeInfo& scheme_info(std::string_view kind, std::string_view name);
// Whether the scheme came from QS_EXTRA_SCHEMES (not a shipped one).
bool is_extra_scheme(std::string_view kind, std::string_view name);
// The names registered under kind.
std::vector<std::string_view> scheme_names(std::string_view kind);

}  // namespace qs::lbm
