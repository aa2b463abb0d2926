#include "hopsim/io/gnuplot.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "hopsim/core/errors.hpp"
#include "hopsim/io/atomic_file.hpp"
#include "hopsim/io/data_paths.hpp"

namespace hopsim {

bool gnuplot_on_path() { return program_on_path("gnuplot"); }

std::string gnuplot_quote(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string gnuplot_script_path(const std::string& png_path) { return companion_path(png_path, ".png", ".gp"); }

std::string write_gnuplot_figure(const std::string& what, const std::string& png_path, const std::string& terminal,
                                 const std::string& body) {
  const std::string figure_name = what + " " + png_path;
  if (!gnuplot_on_path())
    return "gnuplot not found on PATH: " + figure_name + " not written (install gnuplot: apt-get install gnuplot)";
  const auto script = [&](const std::string& output) {
    return "set terminal " + terminal + "\nset output " + gnuplot_quote(output) + "\n" + body;
  };
  // gnuplot writes the figure by name: the atomic file's temporary, committed
  // on success (a link to the figure stays a link; a failure leaves nothing).
  AtomicOutputFile figure(png_path);
  std::fflush(nullptr);  // nothing buffered may be written twice by the child
  std::FILE* pipe = ::popen("gnuplot", "w");
  if (!pipe) return "cannot start gnuplot: " + figure_name + " not written";
  const std::string text = script(figure.temporary_path());
  std::fwrite(text.data(), 1, text.size(), pipe);
  const int status = ::pclose(pipe);
  if (status != 0) return "gnuplot failed (status " + std::to_string(status) + "): " + figure_name + " not written";
  figure.commit();
  write_file_atomically(gnuplot_script_path(png_path), script(png_path));
  return "";
}

}  // namespace hopsim
