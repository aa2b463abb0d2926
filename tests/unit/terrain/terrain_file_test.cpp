// Terrain files (terrain/terrain_file): each table read into its shape, and
// each mistake refused with one line naming the file, the key and what is allowed.
#include "hopsim/terrain/terrain_file.hpp"

#include <gtest/gtest.h>

#include "hopsim/core/errors.hpp"

namespace hopsim {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_terrain(text, "ground.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ParseTerrain, ReadsEveryShape) {
  const TerrainSpec spec = parse_terrain(R"(
[[step]]
x_m = 3
height_m = 0.05
[[step]]
x_m = 6
height_m = -0.05
[[slope]]
from_x_m = 10
to_x_m = 20
angle_deg = -5
[[gap]]
from_x_m = 25
to_x_m = 25.3
[[stairs]]
from_x_m = 30
riser_m = 0.1
tread_m = 0.6
count = 10
[rough]
amplitude_m = 0.02
wavelength_m = 0.5
seed = 3
)", "ground.toml");
  EXPECT_EQ(spec.source, "ground.toml");
  ASSERT_EQ(spec.steps.size(), 2u);
  EXPECT_EQ(spec.steps[1].x_m, 6);
  EXPECT_EQ(spec.steps[1].height_m, -0.05);
  ASSERT_EQ(spec.slopes.size(), 1u);
  EXPECT_EQ(spec.slopes[0].angle_deg, -5);
  ASSERT_EQ(spec.gaps.size(), 1u);
  EXPECT_EQ(spec.gaps[0].to_x_m, 25.3);
  ASSERT_EQ(spec.stairs.size(), 1u);
  EXPECT_EQ(spec.stairs[0].count, 10);
  ASSERT_TRUE(spec.rough);
  EXPECT_EQ(spec.rough->seed, 3u);
  EXPECT_EQ(spec.from_x_m, -10) << "default extent";
  EXPECT_EQ(spec.to_x_m, 100) << "at least 100 m";
  EXPECT_EQ(spec.half_width_m, 10);
}

TEST(ParseTerrain, TheExtentReachesPastTheLastShapeUnlessGiven) {
  EXPECT_EQ(parse_terrain("[[step]]\nx_m = 80\nheight_m = 0.1\n", "t").to_x_m, 130);
  const TerrainSpec given =
      parse_terrain("[extent]\nfrom_x_m = -2\nto_x_m = 30\nhalf_width_m = 3\n", "t");
  EXPECT_EQ(given.from_x_m, -2);
  EXPECT_EQ(given.to_x_m, 30);
  EXPECT_EQ(given.half_width_m, 3);
  EXPECT_TRUE(parse_terrain("", "t").steps.empty()) << "an empty file is the flat ground";
}

TEST(ParseTerrain, RefusesMistakesNamingFileKeyAndAllowed) {
  EXPECT_EQ(error_of("[[step]]\nx_m = 3\n"), "ground.toml: step[1].height_m: missing (expected [-2, 2] m)");
  EXPECT_EQ(error_of("[[step]]\nx_m = 3\nheight_m = 3\n"),
            "ground.toml: step[1].height_m: must be [-2, 2] m, got 3");
  EXPECT_EQ(error_of("[[slope]]\nfrom_x_m = 5\nto_x_m = 4\nangle_deg = 5\n"),
            "ground.toml: slope[1].to_x_m: must be after from_x_m (5 m), got 4");
  EXPECT_EQ(error_of("[[slope]]\nfrom_x_m = 5\nto_x_m = 6\nangle_deg = 50\n"),
            "ground.toml: slope[1].angle_deg: must be [-45, 45] deg, got 50");
  EXPECT_EQ(error_of("[[gap]]\nfrom_x_m = 5\nto_x_m = 5\n"),
            "ground.toml: gap[1].to_x_m: must be after from_x_m (5 m), got 5");
  EXPECT_EQ(error_of("[[stairs]]\nfrom_x_m = 5\nriser_m = 0.1\ntread_m = 0.6\ncount = 0\n"),
            "ground.toml: stairs[1].count: must be an integer [1, 1000], got 0");
  EXPECT_EQ(error_of("[rough]\namplitude_m = 0.02\nwavelength_m = 0.5\n"),
            "ground.toml: rough.seed: missing (expected an integer [0, 1e+15])");
  EXPECT_EQ(error_of("[[steps]]\nx_m = 1\n").rfind("ground.toml: steps: unknown key", 0), 0u) << error_of("[[steps]]\nx_m = 1\n");
  EXPECT_EQ(error_of("[[step]]\nx_m = 3\nheight_m = 0.1\nwidth_m = 1\n").rfind("ground.toml: width_m: unknown key in step[1]", 0), 0u)
      << error_of("[[step]]\nx_m = 3\nheight_m = 0.1\nwidth_m = 1\n");
  EXPECT_EQ(error_of("step = 3\n"), "ground.toml: step: expected [[step]] tables ([[step]] tables: x_m, height_m)");
  EXPECT_EQ(error_of("rough = 3\n"),
            "ground.toml: rough: expected a [rough] table ([rough]: amplitude_m, wavelength_m, seed)");
  EXPECT_EQ(error_of("[[step]\n").rfind("ground.toml:1:", 0), 0u) << "a syntax error names the line";
}

TEST(LoadTerrain, NamesAFileItCannotRead) {
  try {
    load_terrain("/nonexistent/ground.toml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/ground.toml"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hopsim
