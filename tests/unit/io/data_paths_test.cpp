#include "hopsim/io/data_paths.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

namespace hopsim {
namespace {

namespace fs = std::filesystem;

// Sets HOPSIM_DATA_DIR for one test and restores what was there.
class DataDirOverride {
 public:
  explicit DataDirOverride(const char* value) {
    if (const char* old = std::getenv("HOPSIM_DATA_DIR")) saved_ = old;
    if (value) setenv("HOPSIM_DATA_DIR", value, 1); else unsetenv("HOPSIM_DATA_DIR");
  }
  ~DataDirOverride() {
    if (saved_) setenv("HOPSIM_DATA_DIR", saved_->c_str(), 1); else unsetenv("HOPSIM_DATA_DIR");
  }

 private:
  std::optional<std::string> saved_;
};

TEST(DataPaths, FindsTheShippedRobotsWithoutAnyOverride) {
  DataDirOverride none(nullptr);
  EXPECT_TRUE(fs::is_regular_file(robot_file_path("monopod2d.toml"))) << robot_file_path("monopod2d.toml");
  EXPECT_TRUE(fs::is_directory(textures_directory())) << textures_directory();
}

TEST(DataPaths, TheEnvironmentOverrides) {
  DataDirOverride override("/opt/hopsim-data");
  EXPECT_EQ(data_directory(), "/opt/hopsim-data");
  EXPECT_EQ(robot_file_path("biped.toml"), "/opt/hopsim-data/robots/biped.toml");
  EXPECT_EQ(textures_directory(), "/opt/hopsim-data/textures");
}

TEST(DataPaths, AnEmptyOverrideIsIgnored) {
  DataDirOverride empty("");
  EXPECT_NE(data_directory(), "");
  EXPECT_TRUE(fs::is_directory(fs::path(data_directory()) / "robots"));
}

TEST(CompanionPath, ReplacesItsOwnExtensionOrAddsOne) {
  EXPECT_EQ(companion_path("out/fig.csv", ".csv", ".md"), "out/fig.md");
  EXPECT_EQ(companion_path("fig.3-of-4.csv", ".csv", ".png"), "fig.3-of-4.png");
  EXPECT_EQ(companion_path("results", ".csv", ".md"), "results.md");
  EXPECT_EQ(companion_path("results.txt", ".csv", ".md"), "results.txt.md");
  EXPECT_EQ(companion_path("out/run.png", ".png", ".gp"), "out/run.gp");
}

TEST(ProgramOnPath, FindsAnExecutableInAPathDirectory) {
  EXPECT_TRUE(program_on_path("sh"));
  EXPECT_FALSE(program_on_path("hopsim-no-such-program"));
}

}  // namespace
}  // namespace hopsim
