#include "hopsim/io/atomic_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "hopsim/core/errors.hpp"
#include "test_support.hpp"

namespace hopsim {
namespace {

namespace fs = std::filesystem;

class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::scratch_directory("hopsim_atomic");
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string read(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }
  // Everything in the directory but the named files: leftovers of a write.
  size_t entries() const { return static_cast<size_t>(std::distance(fs::directory_iterator(dir_), {})); }

  fs::path dir_;
};

TEST_F(AtomicFile, CommittedFileAppearsWhole) {
  const fs::path path = dir_ / "out.txt";
  {
    AtomicOutputFile file(path.string());
    std::fputs("first line\n", file.stream());
    EXPECT_FALSE(fs::exists(path)) << "the final name must not exist before commit";
    file.commit();
  }
  EXPECT_EQ(read(path), "first line\n");
  EXPECT_EQ(entries(), 1u) << "no temporary left beside it";
}

TEST_F(AtomicFile, BytesAreWrittenWholeAndExactly) {
  const fs::path path = dir_ / "out.bin";
  std::vector<std::uint8_t> bytes(300000);  // more than the stream's buffer, every byte value
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<std::uint8_t>(i * 7 + i / 256);
  write_file_atomically(path.string(), bytes);
  const std::string back = read(path);
  ASSERT_EQ(back.size(), bytes.size());
  EXPECT_TRUE(std::equal(bytes.begin(), bytes.end(), reinterpret_cast<const std::uint8_t*>(back.data())));
  EXPECT_EQ(entries(), 1u);
}

TEST_F(AtomicFile, UncommittedFileLeavesNothingAndKeepsTheOldOne) {
  const fs::path path = dir_ / "out.txt";
  write_file_atomically(path.string(), "old\n");
  {
    AtomicOutputFile file(path.string());
    std::fputs("half-written", file.stream());
  }  // destroyed without commit: a failed run
  EXPECT_EQ(read(path), "old\n");
  EXPECT_EQ(entries(), 1u);
}

TEST_F(AtomicFile, PartialCommitKeepsWhatWasWritten) {
  const fs::path path = dir_ / "log.csv";
  AtomicOutputFile file(path.string());
  std::fputs("t,x\n0,1\n", file.stream());
  file.commit_partial();
  EXPECT_EQ(read(path), "t,x\n0,1\n");
}

TEST_F(AtomicFile, ALinkStaysALinkAndItsTargetIsReplaced) {
  const fs::path target = dir_ / "target.txt", link = dir_ / "link.txt";
  write_file_atomically(target.string(), "old\n");
  fs::create_symlink("target.txt", link);  // relative, as users make them
  write_file_atomically(link.string(), "new\n");
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(read(target), "new\n");
  EXPECT_EQ(entries(), 2u);
}

TEST_F(AtomicFile, ADeviceIsWrittenThroughNotReplaced) {
  write_file_atomically("/dev/null", "discarded\n");
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

TEST_F(AtomicFile, ErrorsNameThePath) {
  const std::string missing = (dir_ / "no_such_dir" / "out.txt").string();
  try {
    AtomicOutputFile file(missing);
    FAIL() << "opening in a missing directory must throw";
  } catch (const EnvironmentError& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  EXPECT_THROW(AtomicOutputFile(dir_.string()), EnvironmentError) << "a directory is not a file";
}

TEST_F(AtomicFile, AFullDeviceFailsAtCommit) {
  AtomicOutputFile file("/dev/full");
  std::string block(1 << 17, 'x');  // more than the stream's buffer
  std::fwrite(block.data(), 1, block.size(), file.stream());
  EXPECT_THROW(file.commit(), EnvironmentError);
}

}  // namespace
}  // namespace hopsim
