// The CSV files a study writes and reads back for resume and merge: a
// header line, then one line per row; cells quoted when they hold a comma,
// a quote or a line break. A line is written whole in one write, and a torn
// last line (a killed writer) is dropped on reading, so a file read back
// holds whole rows only.
#pragma once

#include <string>
#include <vector>

namespace hopsim {

using CsvRow = std::vector<std::string>;

struct CsvTable {
  CsvRow header;
  std::vector<CsvRow> rows;  // whole rows only
};

std::string csv_line(const CsvRow& cells);  // with the newline
std::string csv_text(const CsvRow& header, const std::vector<CsvRow>& rows);
CsvTable read_csv(const std::string& path);  // throws InputError when unreadable

// A CSV file that grows a row at a time (a sweep's OUT.partial): put in
// place whole with the header and the rows it starts with, then each row
// appended in one write.
class CsvAppender {
 public:
  // Throws EnvironmentError naming the path when it cannot be written.
  CsvAppender(const std::string& path, const CsvRow& header, const std::vector<CsvRow>& rows);
  ~CsvAppender();
  CsvAppender(const CsvAppender&) = delete;
  CsvAppender& operator=(const CsvAppender&) = delete;

  void append(const CsvRow& row);  // throws EnvironmentError when the write fails

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace hopsim
