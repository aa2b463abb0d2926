// What the study tests share: a scratch directory per test, running
// hopsweep as a user would, and comparing CSVs apart from timing columns.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "hopsim/study/study_csv.hpp"
#include "hopsim/study/study_table.hpp"
#include "test_support.hpp"

namespace hopsim::test {

namespace fs = std::filesystem;

struct CommandResult {
  int exit_code = -1;
  std::string out, err;
};

inline bool on_path(const std::string& tool) {
  return std::system(("command -v " + tool + " > /dev/null 2>&1").c_str()) == 0;
}

inline std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

inline void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

class StudyDirectory : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::scratch_directory("hopsim_study");
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);  // kept for a look when something failed
  }

  // Runs a shell command line in the scratch directory; stdout and stderr captured.
  CommandResult shell(const std::string& command) const {
    const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    const std::string line =
        "cd '" + dir_.string() + "' && { " + command + " ; } > '" + out.string() + "' 2> '" + err.string() + "'";
    const int status = std::system(line.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), slurp(out), slurp(err)};
  }

  static std::string hopsweep() { return program("hopsweep"); }

  fs::path dir_;
};

// The CSV's rows with the timing columns blanked: what must not depend on
// --jobs, shards or resumes.
inline std::vector<CsvRow> without_timing(const CsvTable& table) {
  std::vector<CsvRow> rows = table.rows;
  for (auto& row : rows)
    for (size_t c = 0; c < table.header.size() && c < row.size(); ++c)
      if (is_timing_column(table.header[c])) row[c].clear();
  return rows;
}

inline void expect_same_results(const fs::path& a, const fs::path& b) {
  const CsvTable ta = read_csv(a.string()), tb = read_csv(b.string());
  EXPECT_EQ(ta.header, tb.header) << a << " vs " << b;
  ASSERT_EQ(ta.rows.size(), tb.rows.size()) << a << " vs " << b;
  const auto ra = without_timing(ta), rb = without_timing(tb);
  for (size_t i = 0; i < ra.size(); ++i) EXPECT_EQ(ra[i], rb[i]) << "row " << i << " of " << a << " vs " << b;
}

}  // namespace hopsim::test
