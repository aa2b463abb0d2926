// Figures through gnuplot: a script's body drawn to a PNG, written whole or
// not at all, with the script kept beside it (OUT.gp) so that a user can
// restyle the figure and draw it again with `gnuplot OUT.gp`.
#pragma once

#include <string>

namespace hopsim {

// gnuplot found on PATH.
bool gnuplot_on_path();

// A double-quoted gnuplot string (quotes and backslashes escaped).
std::string gnuplot_quote(const std::string& text);

// The script beside a figure: "out/run.png" -> "out/run.gp".
std::string gnuplot_script_path(const std::string& png_path);

// Draws `body` (plot commands, after the terminal and output lines) with
// `terminal` ("pngcairo size 900,700 font 'sans,10'") to png_path through a
// temporary renamed into place, and writes the script that makes it to
// gnuplot_script_path(png_path) (its output line names png_path). Returns ""
// when both are written, else a warning naming the figure (`what`, e.g.
// "stability map", and its path) and why not (no gnuplot, gnuplot failed),
// leaving nothing behind. Throws EnvironmentError when a file cannot be written.
std::string write_gnuplot_figure(const std::string& what, const std::string& png_path, const std::string& terminal,
                                 const std::string& body);

}  // namespace hopsim
