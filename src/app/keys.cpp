// `quicksand keys` and `quicksand template`: the scene readers' own records (scene/catalog.hpp).
#include <fmt/format.h>

#include "app/drivers.hpp"
#include "app/result_common.hpp"
#include "scene/catalog.hpp"

namespace qs::app {

std::string keys(const std::string& kind, bool markdown) {
  std::vector<scene::KindReference> refs;
  for (const auto& k : scene::scene_kinds())
    if (kind.empty() || k == kind) refs.push_back(scene::key_reference(k, registered_schemes()));
  if (refs.empty()) scene::key_reference(kind, registered_schemes());  // throws, naming the kinds
  if (markdown) return scene::keys_markdown(refs);
  std::string out;
  for (const auto& r : refs) {
    if (!out.empty()) out += '\n';
    out += scene::keys_text(r);
  }
  return out;
}

std::string scene_template(const std::string& kind) {
  return scene::annotated_template(scene::key_reference(kind, registered_schemes()));
}

}  // namespace qs::app
