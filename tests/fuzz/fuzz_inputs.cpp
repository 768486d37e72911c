// One fuzz target over everything a user types: a scene file (TOML, every kind's reader and the
// unknown-key check), a --set assignment applied to a valid scene, and a spheres CSV. The
// contract: bad input ends in qs::InputError (exit 2, one line naming the key or file:line);
// anything else escaping (another exception, a crash, a sanitizer report) is a finding.
// The first byte picks the target: 's' scene, 'o' override, 'c' spheres CSV (else byte % 3).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <unistd.h>

#include "core/error.hpp"
#include "io/spheres_csv.hpp"
#include "lbm/schemes.hpp"
#include "scene/catalog.hpp"
#include "scene/common.hpp"
#include "dem/contact_laws.hpp"
#include "scene/flow_scene.hpp"
#include "scene/packing_scene.hpp"
#include "scene/quick_scene.hpp"
#include "scene/reader.hpp"

namespace {

const qs::scene::SchemeNames& names() {
  static const qs::scene::SchemeNames n = [] {
    qs::scene::SchemeNames s{qs::lbm::names(qs::lbm::infos(qs::lbm::Collisions{})),
                             qs::lbm::names(qs::lbm::infos(qs::lbm::SolidBoundaries{})),
                             qs::lbm::names(qs::lbm::infos(qs::lbm::PressureBoundaries{})),
                             {},
                             {},
                             {}};
    for (const auto& i : qs::lbm::all_schemes()) {
      if (i.tau_free_steady) s.tau_free_steady.emplace_back(i.name);
      if (!i.conserves_mass) s.leaking.emplace_back(i.name);
    }
    for (const auto& l : qs::dem::contact_law_keys()) s.contact_laws.push_back({l.name, l.keys});
    return s;
  }();
  return n;
}

void read_scene(const qs::scene::Reader& r) {
  const std::string kind = qs::scene::read_kind(r);
  r.check_known(qs::scene::known_keys(qs::scene::key_reference(kind, names())));
  qs::scene::read_name(r, "unnamed");
  if (kind == "flow") qs::scene::read_flow_scene(r, names());
  else if (kind == "packing") qs::scene::read_packing_scene(r, names());
  else qs::scene::read_quick_scene(r, names());
  r.finish();
}

// A valid flow scene for the --set target (scenes/flow/channel.toml's keys).
constexpr std::string_view kBase = R"(kind = "flow"
name = "fuzz"
[fluid]
density = 1000.0
kinematic_viscosity = 1.0e-6
[geometry]
type = "channel"
width = 1.0e-3
nodes_per_width = 8
[drive]
body_force = 10.0
)";

void spheres_csv(std::string_view text) {
  // The reader takes a path: one scratch file per process.
  static const std::filesystem::path p =
      std::filesystem::temp_directory_path() / ("qs_fuzz_spheres_" + std::to_string(::getpid()) + ".csv");
  {
    std::ofstream f(p, std::ios::binary | std::ios::trunc);
    f.write(text.data(), std::streamsize(text.size()));
  }
  qs::io::read_spheres_csv(p);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const char sel = char(data[0]);
  const std::string_view body(reinterpret_cast<const char*>(data) + 1, size - 1);
  const int target = sel == 's' ? 0 : sel == 'o' ? 1 : sel == 'c' ? 2 : data[0] % 3;
  try {
    if (target == 0) {
      read_scene(qs::scene::Reader::from_string(body, "<fuzz>"));
    } else if (target == 1) {
      auto r = qs::scene::Reader::from_string(kBase, "<fuzz base>");
      r.apply_override(std::string(body));
      read_scene(r);
    } else {
      spheres_csv(body);
    }
  } catch (const qs::InputError&) {
    // the contract: a clear refusal
  }
  return 0;
}
