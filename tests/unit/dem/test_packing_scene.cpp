#include <gtest/gtest.h>

#include <string>

#include "core/error.hpp"
#include "scene/packing_scene.hpp"

using qs::scene::Reader;

namespace {
const std::string kBase = R"(kind = "packing"
name = "t"
[grains]
count = 200
d_min = 0.4e-3
d_max = 0.8e-3
[box]
lx = 2.4e-3
ly = 2.4e-3
)";

// Reads kBase with one override; returns the InputError message ("" if none).
std::string error_of(const std::string& set) {
  auto r = Reader::from_string(kBase, "t.toml");
  if (!set.empty()) r.apply_override(set);
  try {
    (void)qs::scene::read_kind(r);
    (void)qs::scene::read_packing_scene(r);
    r.finish();
  } catch (const qs::InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(PackingScene, DefaultsFromGrainsAndBoxOnly) {
  auto r = Reader::from_string(kBase, "t.toml");
  EXPECT_EQ(qs::scene::read_kind(r), "packing");
  const auto s = qs::scene::read_packing_scene(r);
  r.finish();
  EXPECT_EQ(s.grains.beta_a, 2.0);
  EXPECT_EQ(s.contact.deposition_friction, 0.0);
  EXPECT_EQ(s.slices.count, 5);
  EXPECT_EQ(s.gravity.g, 9.81);
}

TEST(PackingScene, BadInputNamesTheKeyOnOneLine) {
  const std::pair<std::string, std::string> cases[] = {
      {"grains.d_min=0.8e-3", "grains.d_min"},   {"grains.d_min=0.9e-3", "grains.d_min"},
      {"grains.beta_a=0", "grains.beta_a"},      {"grains.beta_b=-1", "grains.beta_b"},
      {"grains.count=0", "grains.count"},        {"contact.friction=-0.1", "contact.friction"},
      {"contact.damping=1.0", "contact.damping"}, {"contact.damping=-0.1", "contact.damping"},
      {"box.lx=0.5e-3", "box.lx"},               {"box.ly=0.7e-3", "box.ly"},
      {"grains.count=\"many\"", "grains.count"}, {"contact.fricton=0.2", "contact.fricton"},
  };
  for (const auto& [set, key] : cases) {
    const std::string msg = error_of(set);
    EXPECT_NE(msg.find(key), std::string::npos) << set << " -> '" << msg << "'";
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
  EXPECT_EQ(error_of(""), "");
}
