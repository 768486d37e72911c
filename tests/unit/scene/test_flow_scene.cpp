// Scene reading: the accuracy shorthand sets defaults that explicit keys override.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "scene/flow_scene.hpp"

using namespace qs::scene;

namespace {
const SchemeNames kNames{{"bgk", "trt"}, {"halfway_bounce_back", "bouzidi"}, {"zou_he"}, {"trt", "halfway_bounce_back"}, {},
                          {{"paper", {"tangential_viscosity"}}, {"spring", {"tangential_stiffness_ratio", "tangential_damping"}}}};
const char* kBase = R"(kind = "flow"
[geometry]
type = "sphere_array"
solid_fraction = 0.125
diameter = 1e-3
[drive]
pressure_drop = 1e-4
)";
}  // namespace

TEST(FlowScene, AccuracyPresetSetsBoundaryAndResolution) {
  auto r = Reader::from_string(std::string(kBase) + "[lattice]\naccuracy = \"balanced\"\n");
  const auto s = read_flow_scene(r, kNames);
  EXPECT_EQ(s.lattice.solid_boundary, "bouzidi");
  EXPECT_EQ(std::get<qs::scene::SphereArrayGeometry>(s.geometry).nodes_per_diameter, 12);
}

TEST(FlowScene, PackingsGetThePackingResolution) {
  // The packing's permeability converges more slowly than the sphere array's drag: balanced is
  // 12 nodes per diameter on an array but 16 per d_min on a packing (flow_scene.hpp).
  auto r = Reader::from_string(R"(kind = "flow"
[geometry]
type = "packing"
file = "spheres.csv"
box = [1e-3, 1e-3, 1e-3]
[drive]
pressure_drop = 1e-4
[lattice]
accuracy = "balanced"
)");
  const auto s = read_flow_scene(r, kNames);
  EXPECT_EQ(s.lattice.solid_boundary, "bouzidi");
  EXPECT_EQ(std::get<qs::scene::PackingGeometry>(s.geometry).nodes_per_d_min, 16);
}

TEST(FlowScene, ExplicitKeysOverrideThePreset) {
  auto r2 = Reader::from_string(std::string(R"(kind = "flow"
[geometry]
type = "sphere_array"
solid_fraction = 0.125
diameter = 1e-3
nodes_per_diameter = 20
[drive]
pressure_drop = 1e-4
[lattice]
accuracy = "accurate"
solid_boundary = "halfway_bounce_back"
)"));
  const auto s = read_flow_scene(r2, kNames);
  EXPECT_EQ(s.lattice.solid_boundary, "halfway_bounce_back");
  EXPECT_EQ(std::get<qs::scene::SphereArrayGeometry>(s.geometry).nodes_per_diameter, 20);
}

TEST(FlowScene, WithoutPresetTheResolutionIsRequired) {
  auto r = Reader::from_string(kBase);
  EXPECT_THROW(read_flow_scene(r, kNames), qs::InputError);
}

TEST(FlowScene, UnknownPresetIsBadInput) {
  auto r = Reader::from_string(std::string(kBase) + "[lattice]\naccuracy = \"best\"\n");
  EXPECT_THROW(read_flow_scene(r, kNames), qs::InputError);
}

TEST(FlowScene, NoStateExtrapolationByDefaultWhereTheWallLeaksMass) {
  // SchemeInfo::conserves_mass false (the registry passes it as SchemeNames::leaking): a leak can
  // leave a pore filling at a constant rate, and the extrapolation would jump along that drift.
  SchemeNames names = kNames;
  names.leaking = {"bouzidi"};
  const auto scene = [&](const std::string& lattice) {
    auto r = Reader::from_string("kind = \"flow\"\n[geometry]\ntype = \"sphere_array\"\nsolid_fraction = 0.125\n"
                                 "diameter = 1e-3\nnodes_per_diameter = 12\n[drive]\npressure_drop = 1e-4\n[lattice]\n" + lattice);
    return read_flow_scene(r, names);
  };
  EXPECT_EQ(scene("solid_boundary = \"halfway_bounce_back\"\n").run.extrapolation, 3);
  EXPECT_EQ(scene("solid_boundary = \"bouzidi\"\n").run.extrapolation, 0);
  EXPECT_EQ(scene("solid_boundary = \"bouzidi\"\n[run]\nextrapolation = 2\n").run.extrapolation, 2);
}
