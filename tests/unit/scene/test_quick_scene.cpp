// Scene reading of kind = "quick_condition": where the sample ends.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "scene/quick_scene.hpp"

using namespace qs::scene;

namespace {
const SchemeNames kNames{{"bgk", "trt"}, {"halfway_bounce_back", "bouzidi"}, {"zou_he"}, {"trt", "halfway_bounce_back"}, {},
                          {{"paper", {"tangential_viscosity"}}, {"spring", {"tangential_stiffness_ratio", "tangential_damping"}}}};
const char* kBase = R"(kind = "quick_condition"
[grains]
count = 30
d_min = 0.4e-3
d_max = 0.8e-3
[box]
lx = 1.2e-3
ly = 1.2e-3
[lattice]
nodes_per_d_min = 6
)";
}  // namespace

TEST(QuickScene, TheSampleIsTheBulkEquivalentByDefault) {
  auto r = Reader::from_string(kBase);
  EXPECT_EQ(read_quick_scene(r, kNames).sample_top, "bulk_equivalent");
}

TEST(QuickScene, TheHighestGrainCanEndTheSample) {
  auto r = Reader::from_string(std::string(kBase) + "[sample]\ntop = \"highest_grain\"\n");
  EXPECT_EQ(read_quick_scene(r, kNames).sample_top, "highest_grain");
}

TEST(QuickScene, AnUnknownSampleTopIsBadInput) {
  auto r = Reader::from_string(std::string(kBase) + "[sample]\ntop = \"surface\"\n");
  EXPECT_THROW(read_quick_scene(r, kNames), qs::InputError);
}
