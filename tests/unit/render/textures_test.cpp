#include "hopsim/render/textures.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "hopsim/core/errors.hpp"
#include "hopsim/render/offscreen_context.hpp"

namespace hopsim {
namespace {

namespace fs = std::filesystem;

std::string error_of(const std::string& directory, const std::string& file) {
  try {
    load_texture_image(directory, file);
  } catch (const EnvironmentError& error) {
    return error.what();
  }
  return "no error";
}

TEST(Textures, TheShippedTexturesLoad) {
  for (const char* name : {"ground.png", "sky.png"}) {
    const RgbImage image = load_texture_image(default_textures_dir(), name);
    EXPECT_GT(image.width, 0) << name;
    EXPECT_GT(image.height, 0) << name;
    EXPECT_EQ(image.pixels.size(), static_cast<std::size_t>(image.width) * image.height * 3) << name;
  }
}

TEST(Textures, AMissingOrBrokenTextureIsAnEnvironmentErrorNamingTheFile) {
  const fs::path directory = fs::temp_directory_path() / ("hopsim_textures_test_" + std::to_string(getpid()));
  fs::create_directories(directory);
  EXPECT_NE(error_of(directory.string(), "ground.png").find((directory / "ground.png").string()),
            std::string::npos);
  std::ofstream(directory / "sky.png") << "not a png";
  EXPECT_NE(error_of(directory.string(), "sky.png").find((directory / "sky.png").string()),
            std::string::npos);
  fs::remove_all(directory);
}

TEST(Textures, AGlTextureOwnsItsNameAndMovesIt) {
  OffscreenContext context(16, 16);
  context.make_current();
  const RgbImage image{2, 2, std::vector<std::uint8_t>(12, 200)};
  GlTexture first(image, TextureWrap::Repeat, TextureWrap::ClampToEdge);
  GlTexture second(image, TextureWrap::Repeat, TextureWrap::Repeat);
  EXPECT_NE(first.name(), 0u);
  EXPECT_NE(second.name(), 0u);
  EXPECT_NE(first.name(), second.name());
  const unsigned int name = first.name();
  GlTexture moved(std::move(first));
  EXPECT_EQ(moved.name(), name);
  EXPECT_EQ(first.name(), 0u);  // NOLINT(bugprone-use-after-move): moved-from is empty
  EXPECT_EQ(GlTexture().name(), 0u);
}

}  // namespace
}  // namespace hopsim
