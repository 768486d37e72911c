// Issue 18: the key reference comes from the readers' own records; unknown keys and sections
// name the nearest valid one (and win over the required key a typo hides); old names warn;
// scene.resolved.toml reads back as the same scene.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/error.hpp"
#include "core/progress.hpp"
#include "scene/catalog.hpp"
#include "scene/reader.hpp"

using namespace qs::scene;

namespace {
const SchemeNames kNames{{"bgk", "trt"}, {"halfway_bounce_back", "bouzidi"}, {"zou_he"}, {"trt", "halfway_bounce_back"}, {},
                          {{"paper", {"tangential_viscosity"}}, {"spring", {"tangential_stiffness_ratio", "tangential_damping"}}}};

// The message of the InputError that reading the scene (checked against its kind's keys) throws.
std::string error_of(const std::string& toml, const std::string& kind) {
  auto r = Reader::from_string(toml, "t.toml");
  try {
    r.check_known(known_keys(key_reference(kind, kNames)));
    read_kind_scene(r, kind, kNames);
    r.finish();
  } catch (const qs::InputError& e) {
    return e.what();
  }
  return "";
}

const char* kPacking = R"(kind = "packing"
[grains]
count = 10
d_min = 0.4e-3
d_max = 0.8e-3
[box]
lx = 2e-3
ly = 2e-3
)";

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  s.replace(s.find(from), from.size(), to);
  return s;
}
}  // namespace

TEST(Keys, EditDistance) {
  EXPECT_EQ(edit_distance("box", "boxx"), 1u);
  EXPECT_EQ(edit_distance("dmax", "d_max"), 1u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
}

TEST(Keys, AValidSceneReads) { EXPECT_EQ(error_of(kPacking, "packing"), ""); }

TEST(Keys, ATypoIsReportedBeforeTheRequiredKeyItHides) {
  // Without the check, grains.d_max would be reported missing.
  EXPECT_EQ(error_of(replaced(kPacking, "d_max", "dmax"), "packing"),
            "t.toml:5: unknown key 'grains.dmax' (did you mean grains.d_max?)");
  EXPECT_EQ(error_of(replaced(kPacking, "[box]", "[boxx]"), "packing"),
            "t.toml:6: unknown section '[boxx]' (did you mean [box]?)");
}

TEST(Keys, AnUnknownKeyNamesTheNearestOrTheSectionsKeys) {
  const std::string flow = R"(kind = "flow"
[geometry]
type = "channel"
width = 1e-3
nodes_per_width = 8
[drive]
body_force = 1.0
)";
  EXPECT_EQ(error_of(flow + "[fluid]\nviscosity = 1e-6\n", "flow"),
            "t.toml:9: unknown key 'fluid.viscosity' (did you mean fluid.kinematic_viscosity?)");
  EXPECT_EQ(error_of(flow + "[fluid]\nmu = 1e-3\n", "flow"),
            "t.toml:9: unknown key 'fluid.mu' (the keys of [fluid]: density, kinematic_viscosity)");
  EXPECT_EQ(error_of("tau = 0.8\n" + flow, "flow"), "t.toml:1: unknown key 'tau' (did you mean lattice.tau?)");
  // A key of the kind that this scene's branch does not read says when it is read.
  EXPECT_EQ(error_of(flow + "[lattice]\nnodes_per_d_min = 8\n", "flow"),
            "t.toml:9: lattice.nodes_per_d_min: not used by this scene (read only with geometry.type = \"sphere_array\" "
            "or \"packing\")");
}

TEST(Keys, AnOldNameReadsWithAWarningNamingTheNewOne) {
  const std::string sc = R"(kind = "flow"
[geometry]
type = "sphere_array"
solid_fraction = 0.125
diameter = 1e-3
nodes_per_diameter = 9
[drive]
pressure_drop = 1e-4
)";
  qs::Progress::clear_warnings();
  auto r = Reader::from_string(sc, "t.toml");
  r.check_known(known_keys(key_reference("flow", kNames)));
  read_kind(r);
  const auto s = read_flow_scene(r, kNames);
  r.finish();
  EXPECT_EQ(std::get<qs::scene::SphereArrayGeometry>(s.geometry).nodes_per_diameter, 9);
  ASSERT_EQ(qs::Progress::warnings().size(), 1u);
  EXPECT_NE(qs::Progress::warnings()[0].find("write 'lattice.nodes_per_d_min'"), std::string::npos);
  // The resolved scene uses the new name.
  EXPECT_NE(r.resolved_toml().find("[lattice]"), std::string::npos);
  EXPECT_EQ(r.resolved_toml().find("nodes_per_diameter"), std::string::npos);
  // Both names at once: which one?
  EXPECT_NE(error_of(sc + "[lattice]\nnodes_per_d_min = 9\n", "flow").find("is the old name of lattice.nodes_per_d_min"),
            std::string::npos);
}

TEST(Keys, EveryKeyOfEveryKindHasAMeaningAndTheResolutionOneName) {
  for (const auto& kind : scene_kinds()) {
    const auto ref = key_reference(kind, kNames);
    EXPECT_GT(ref.keys.size(), 10u) << kind;
    bool resolution = false;
    for (const auto& e : ref.keys) {
      EXPECT_FALSE(e.record.meaning.empty()) << kind << ": " << e.record.key << " has no meaning (a Doc at its read)";
      EXPECT_FALSE(e.record.type.empty()) << e.record.key;
      resolution |= e.record.key == "lattice.nodes_per_d_min";
    }
    if (kind != "packing") {
      EXPECT_TRUE(resolution) << kind;
    }
  }
}

TEST(Keys, TheConditionsComeFromTheBranches) {
  const auto ref = key_reference("quick_condition", kNames);
  auto condition = [&](const std::string& key) {
    for (const auto& e : ref.keys)
      if (e.record.key == key) return e.condition;
    return std::string("(absent)");
  };
  EXPECT_EQ(condition("grains.count"), "without grains.file");
  EXPECT_EQ(condition("grains.density"), "");
  EXPECT_EQ(condition("grains.file"), "");
  EXPECT_EQ(condition("contact.tangential_damping"), "with contact.scheme = \"spring\"");
  EXPECT_EQ(condition("grains.cloud_solid_fraction"), "with grains.placement = \"cloud\"");
}

TEST(Keys, EveryTemplateIsAValidSceneOfItsKind) {
  for (const auto& kind : scene_kinds()) {
    const auto ref = key_reference(kind, kNames);
    const std::string text = annotated_template(ref);
    EXPECT_EQ(error_of(text, kind), "") << text;
  }
}

TEST(Keys, TheResolvedSceneReadsBackAsTheSameScene) {
  for (const auto& kind : scene_kinds()) {
    auto r = Reader::from_string(key_reference(kind, kNames).template_toml, "t.toml");
    read_kind_scene(r, kind, kNames);
    const std::string resolved = r.resolved_toml("# header\n");
    auto again = Reader::from_string(resolved, "resolved.toml");
    again.check_known(known_keys(key_reference(kind, kNames)));
    read_kind_scene(again, kind, kNames);
    again.finish();  // every key it wrote is one the readers read
    EXPECT_EQ(again.resolved_toml("# header\n"), resolved) << kind;
    for (const auto& rec : r.records()) EXPECT_TRUE(again.has(rec.key) || rec.value.empty()) << rec.key;
  }
}

TEST(Keys, ResolvedNumbersReadBackToTheSameDouble) {
  auto r = Reader::from_string("[a]\nx = 0.1\ny = 3\nz = 1e-300\nw = 123456789.123456789\n", "t.toml");
  const double x = r.number("a.x", 0.0, "", Range::any()), y = r.number("a.y", 0.0, "", Range::any());
  const double z = r.number("a.z", 0.0, "", Range::any()), w = r.number("a.w", 0.0, "", Range::any());
  auto back = Reader::from_string(r.resolved_toml(), "back.toml");
  EXPECT_EQ(back.number("a.x", 1.0, "", Range::any()), x);
  EXPECT_EQ(back.number("a.y", 1.0, "", Range::any()), y);
  EXPECT_EQ(back.number("a.z", 1.0, "", Range::any()), z);
  EXPECT_EQ(back.number("a.w", 1.0, "", Range::any()), w);
  EXPECT_NE(r.resolved_toml().find("y = 3.0"), std::string::npos);  // a float stays a float in TOML
}

// Every scene of the repository passes the check with its current key names: the catalog's
// variants reach every branch these scenes take (else a valid key would be refused as unknown).
TEST(Keys, EveryRepositorySceneUsesKnownCurrentKeys) {
  namespace fs = std::filesystem;
  const fs::path root = QS_SOURCE_DIR;
  int scenes = 0;
  for (const char* dir : {"scenes", "validation", "bench", "tests/integration"})
    for (const auto& f : fs::recursive_directory_iterator(root / dir)) {
      const auto name = f.path().filename().string();
      if (f.path().extension() != ".toml" || name == "case.toml") continue;
      // validation/bad_input's broken scenes are broken on purpose
      if (name == "bad_syntax.toml" || name.rfind("typo_", 0) == 0) continue;
      auto r = Reader::from_file(f.path());
      if (!r.has("kind")) continue;  // not a scene
      qs::Progress::clear_warnings();
      const std::string kind = read_kind(r);
      EXPECT_NO_THROW({
        r.check_known(known_keys(key_reference(kind, kNames)));
        read_kind_scene(r, kind, kNames);
        r.finish();
      }) << f.path();
      EXPECT_TRUE(qs::Progress::warnings().empty()) << f.path() << ": " << qs::Progress::warnings().front();
      ++scenes;
    }
  EXPECT_GE(scenes, 15);
}
