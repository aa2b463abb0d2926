#include "hopsim/study/study_csv.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "hopsim/core/errors.hpp"
#include "study_test_support.hpp"

namespace hopsim {
namespace {

namespace fs = std::filesystem;

// A scratch directory per test, with short names for its files.
class StudyCsv : public test::StudyDirectory {
 protected:
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  void write(const std::string& name, const std::string& text) const { test::write_text(dir_ / name, text); }
  std::string read(const std::string& name) const { return test::slurp(dir_ / name); }
};

TEST(CsvLine, QuotesOnlyCellsThatNeedIt) {
  EXPECT_EQ(csv_line({"T3.1-orig", "0", "", "0.7"}), "T3.1-orig,0,,0.7\n");
  EXPECT_EQ(csv_line({"a,b"}), "\"a,b\"\n");
  EXPECT_EQ(csv_line({"say \"hi\""}), "\"say \"\"hi\"\"\"\n");
  EXPECT_EQ(csv_line({"two\nlines", "cr\r"}), "\"two\nlines\",\"cr\r\"\n");
  EXPECT_EQ(csv_line({}), "\n");
}

TEST(CsvText, IsTheHeaderThenEachRow) {
  EXPECT_EQ(csv_text({"case", "index"}, {{"a", "0"}, {"b", "1"}}), "case,index\na,0\nb,1\n");
  EXPECT_EQ(csv_text({"case", "index"}, {}), "case,index\n");
}

TEST_F(StudyCsv, CellsRoundTripWhateverTheyHold) {
  const CsvRow header{"case", "index", "note"};
  const std::vector<CsvRow> rows{
      {"a", "0", "plain"}, {"b", "1", "comma, \"quote\" and\nnewline"}, {"c", "2", ""}, {"d", "3", "\"\""}};
  write("t.csv", csv_text(header, rows));
  const CsvTable table = read_csv(path("t.csv"));
  EXPECT_EQ(table.header, header);
  EXPECT_EQ(table.rows, rows);
}

TEST_F(StudyCsv, ATornLastLineIsDroppedAndCarriageReturnsIgnored) {
  write("t.csv", "case,index\r\na,0\r\nb,1\r\nc,");
  const CsvTable table = read_csv(path("t.csv"));
  EXPECT_EQ(table.header, (CsvRow{"case", "index"}));
  EXPECT_EQ(table.rows, (std::vector<CsvRow>{{"a", "0"}, {"b", "1"}}));
}

TEST_F(StudyCsv, AnEmptyFileHasNoHeaderAndNoRows) {
  write("t.csv", "");
  const CsvTable table = read_csv(path("t.csv"));
  EXPECT_TRUE(table.header.empty());
  EXPECT_TRUE(table.rows.empty());
}

TEST_F(StudyCsv, AMissingFileIsAnInputErrorNamingIt) {
  try {
    read_csv(path("nowhere.csv"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("nowhere.csv"), std::string::npos) << e.what();
  }
}

TEST_F(StudyCsv, AnAppenderStartsWholeAndGrowsARowAtATime) {
  write("p.csv", "rows of an earlier study\n");
  {
    CsvAppender file(path("p.csv"), {"case", "index"}, {{"a", "0"}});
    EXPECT_EQ(read("p.csv"), "case,index\na,0\n");  // replaced, not appended to
    file.append({"b", "1"});
    EXPECT_EQ(read("p.csv"), "case,index\na,0\nb,1\n");  // on disk at once: a kill keeps it
    file.append({"c,d", "2"});
  }
  EXPECT_EQ(read_csv(path("p.csv")).rows, (std::vector<CsvRow>{{"a", "0"}, {"b", "1"}, {"c,d", "2"}}));
}

TEST_F(StudyCsv, AnAppenderWhereNothingCanBeWrittenIsAnEnvironmentError) {
  EXPECT_THROW(CsvAppender(path("no/such/dir/p.csv"), {"case"}, {}), EnvironmentError);
  EXPECT_FALSE(fs::exists(dir_ / "no"));
}

}  // namespace
}  // namespace hopsim
