#include "hopsim/study/study_csv.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "hopsim/core/errors.hpp"
#include "hopsim/io/atomic_file.hpp"

namespace hopsim {

std::string csv_line(const CsvRow& cells) {
  std::string out;
  for (size_t i = 0; i < cells.size(); ++i) {
    if (i) out += ',';
    const std::string& c = cells[i];
    if (c.find_first_of(",\"\n\r") == std::string::npos) {
      out += c;
    } else {
      out += '"';
      for (char ch : c) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
      out += '"';
    }
  }
  return out + "\n";
}

std::string csv_text(const CsvRow& header, const std::vector<CsvRow>& rows) {
  std::string text = csv_line(header);
  for (const auto& row : rows) text += csv_line(row);
  return text;
}

CsvTable read_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open CSV file (" + std::string(std::strerror(errno)) + ")");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  CsvTable table;
  CsvRow row;
  std::string field;
  bool quoted = false, first = true;
  for (size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (quoted) {
      if (ch == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (ch == '"') {
        quoted = false;
      } else {
        field += ch;
      }
    } else if (ch == '"') {
      quoted = true;
    } else if (ch == ',') {
      row.push_back(std::move(field));
      field.clear();
    } else if (ch == '\n') {
      row.push_back(std::move(field));
      field.clear();
      if (first)
        table.header = std::move(row);
      else
        table.rows.push_back(std::move(row));
      first = false;
      row.clear();
    } else if (ch != '\r') {
      field += ch;
    }
  }
  // Whatever follows the last newline is a row a killed writer did not finish: dropped.
  return table;
}

CsvAppender::CsvAppender(const std::string& path, const CsvRow& header, const std::vector<CsvRow>& rows) : path_(path) {
  write_file_atomically(path_, csv_text(header, rows));
  fd_ = ::open(path_.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd_ < 0)
    throw EnvironmentError(path_ + ": cannot open for appending (" + std::string(std::strerror(errno)) + ")");
}

CsvAppender::~CsvAppender() { ::close(fd_); }

void CsvAppender::append(const CsvRow& row) {
  const std::string line = csv_line(row);
  const char* data = line.data();
  size_t size = line.size();
  while (size > 0) {
    const ssize_t n = ::write(fd_, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw EnvironmentError(path_ + ": write failed (" + std::string(std::strerror(errno)) + ")");
    data += n;
    size -= static_cast<size_t>(n);
  }
}

}  // namespace hopsim
