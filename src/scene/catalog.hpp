#pragma once
// The key reference, made by the readers themselves: each kind's template scene is read once as
// it is and once per variant (one per branch a reader takes: a geometry type, a placement, a
// contact scheme, a grains file), and what the Reader recorded is every key the kind knows, with
// its unit, default, range and meaning. `quicksand keys`, `quicksand template`,
// docs/scene-reference.md and the unknown-key check all come from here.
#include <string>
#include <vector>

#include "scene/flow_scene.hpp"
#include "scene/reader.hpp"

namespace qs::scene {

const std::vector<std::string>& scene_kinds();  // flow, packing, quick_condition

// Reads a scene of that kind as its driver does (kind, name, every section; not finish()).
void read_kind_scene(const Reader& r, const std::string& kind, const SchemeNames& names);

struct KeyEntry {
  KeyRecord record;       // as the template (or the first variant that reads it) recorded it
  std::string condition;  // "" (always read), else e.g. "with geometry.type = \"channel\" or \"duct\""
  bool in_template = false;  // given in the template scene (printed uncommented)
};

struct KindReference {
  std::string kind;
  std::string template_toml;  // the template scene: a run that works as is
  std::vector<KeyEntry> keys;  // in the order the readers ask for them
};

// Throws std::logic_error if a template or a variant does not read (a bug, not bad input).
KindReference key_reference(const std::string& kind, const SchemeNames& names);
KnownKeys known_keys(const KindReference& ref);

// `quicksand keys KIND`: one block per key.
std::string keys_text(const KindReference& ref);
// docs/scene-reference.md: every kind, one table each.
std::string keys_markdown(const std::vector<KindReference>& refs);
// `quicksand template KIND`: the template scene with every other key commented out, annotated.
std::string annotated_template(const KindReference& ref);

}  // namespace qs::scene
