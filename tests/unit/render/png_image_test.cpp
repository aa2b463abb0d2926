#include "hopsim/render/png_image.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "hopsim/core/errors.hpp"
#include "test_support.hpp"

namespace hopsim {
namespace {

namespace fs = std::filesystem;

class PngImage : public ::testing::TestWithParam<PngCompression> {
 protected:
  void SetUp() override {
    dir_ = test::scratch_directory("hopsim_png_image");
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::size_t entries() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir_), {}));
  }
  void write(const std::string& file, const RgbImage& image) const { write_png(file, image, GetParam()); }

  fs::path dir_;
};

RgbImage noise_image(int width, int height, unsigned seed) {
  std::mt19937 random(seed);
  RgbImage image{width, height, std::vector<std::uint8_t>(static_cast<std::size_t>(width) * height * 3)};
  for (auto& byte : image.pixels) byte = static_cast<std::uint8_t>(random());
  return image;
}

std::vector<char> file_bytes(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

TEST_P(PngImage, RoundTripsExactly) {
  for (auto [width, height] : {std::pair{1, 1}, {3, 7}, {640, 480}, {999, 2}}) {
    RgbImage image = noise_image(width, height, 7);
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {  // long runs, short runs, runs across rows
      if ((i / 700) % 3 != 0 || i % 5 == 0) image.pixels[i] = 7;
    }
    write(path("image.png"), image);
    const RgbImage back = read_png(path("image.png"));
    EXPECT_EQ(back.width, width);
    EXPECT_EQ(back.height, height);
    EXPECT_EQ(back.pixels, image.pixels) << width << "x" << height;
  }
}

TEST_P(PngImage, IdenticalPixelsGiveIdenticalBytes) {
  const RgbImage image = noise_image(64, 48, 3);
  write(path("a.png"), image);
  write(path("b.png"), image);
  EXPECT_EQ(file_bytes(path("a.png")), file_bytes(path("b.png")));
}

TEST_P(PngImage, ALinkStaysALinkAndItsTargetGetsThePng) {
  const RgbImage old_image = noise_image(16, 16, 1), new_image = noise_image(16, 16, 2);
  write(path("target.png"), old_image);
  fs::create_symlink("target.png", dir_ / "link.png");  // relative, as users make them
  write(path("link.png"), new_image);
  EXPECT_TRUE(fs::is_symlink(dir_ / "link.png"));
  EXPECT_EQ(read_png(path("target.png")).pixels, new_image.pixels);
  EXPECT_EQ(entries(), 2u) << "no temporary left";
  // A link to a file not there yet: the file appears, the link stays.
  fs::create_symlink(dir_ / "later.png", dir_ / "dangling.png");
  write(path("dangling.png"), new_image);
  EXPECT_TRUE(fs::is_symlink(dir_ / "dangling.png"));
  EXPECT_EQ(read_png(path("later.png")).pixels, new_image.pixels);
}

TEST_P(PngImage, DevicesAreWrittenThroughNotReplaced) {
  const RgbImage image = noise_image(16, 16, 4);
  EXPECT_NO_THROW(write("/dev/null", image));
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  try {
    write("/dev/full", image);
    FAIL() << "expected EnvironmentError";
  } catch (const EnvironmentError& error) {
    EXPECT_NE(std::string(error.what()).find("/dev/full"), std::string::npos) << error.what();
  }
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
}

TEST_P(PngImage, UnwritablePlacesAreEnvironmentErrorsNamingThePath) {
  const RgbImage image = noise_image(16, 16, 5);
  for (const std::string& bad : {path("missing/frame.png"), dir_.string()}) {
    try {
      write(bad, image);
      FAIL() << "expected EnvironmentError for " << bad;
    } catch (const EnvironmentError& error) {
      EXPECT_NE(std::string(error.what()).find(bad), std::string::npos) << error.what();
    }
  }
  EXPECT_EQ(entries(), 0u);
}

// Runs in a child process: returns its exit code, 0 when the failure was clean.
int write_png_into_a_full_disk(const std::string& path, PngCompression compression) {
  std::signal(SIGXFSZ, SIG_IGN);  // a failing write() instead of a killed process
  const rlimit limit{16 * 1024, 16 * 1024};
  setrlimit(RLIMIT_FSIZE, &limit);
  try {
    write_png(path, noise_image(640, 480, 3), compression);
    return 3;  // wrote 900 kB under a 16 KiB limit?
  } catch (const EnvironmentError& error) {
    if (std::string(error.what()).find(path) == std::string::npos) return 4;
  }
  const fs::path directory = fs::path(path).parent_path();
  if (std::distance(fs::directory_iterator(directory), {}) != 0) return 5;  // a partial file or temporary
  return 0;
}

TEST_P(PngImage, FullDiskLeavesNothingBehind) {
  // A child process with a 16 KiB file size limit stands in for a full
  // disk: writes fail with EFBIG partway through, as with /dev/full.
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  const std::string file = path("frame.png");
  // The child runs the fixture again (its own directory, which it checks and
  // then removes, since it ends without TearDown).
  EXPECT_EXIT(
      {
        const int code = write_png_into_a_full_disk(file, GetParam());
        fs::remove_all(dir_);
        std::_Exit(code);
      },
      ::testing::ExitedWithCode(0), "");
}

TEST_P(PngImage, AMismatchedSizeIsRejectedBeforeAnythingIsWritten) {
  const std::vector<std::uint8_t> pixels(16 * 16 * 3, 0);
  EXPECT_THROW(write_png(path("a.png"), 16, 15, pixels, GetParam()), std::invalid_argument);
  EXPECT_THROW(write_png(path("a.png"), 0, 0, {}, GetParam()), std::invalid_argument);
  EXPECT_EQ(entries(), 0u);
}

INSTANTIATE_TEST_SUITE_P(Compressions, PngImage,
                         ::testing::Values(PngCompression::Fast, PngCompression::Small),
                         [](const auto& info) {
                           return info.param == PngCompression::Fast ? "Fast" : "Small";
                         });

TEST(ReadPng, AMissingOrBrokenFileIsAnEnvironmentErrorNamingIt) {
  const fs::path dir = fs::temp_directory_path() / ("hopsim_read_png_" + std::to_string(getpid()));
  fs::create_directories(dir);
  for (const std::string name : {"none.png", "broken.png"}) {
    if (name == "broken.png") std::ofstream(dir / name) << "not a png";
    try {
      read_png((dir / name).string());
      FAIL() << "expected EnvironmentError for " << name;
    } catch (const EnvironmentError& error) {
      EXPECT_NE(std::string(error.what()).find((dir / name).string()), std::string::npos) << error.what();
    }
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hopsim
