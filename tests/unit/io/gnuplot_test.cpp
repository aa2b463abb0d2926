#include "hopsim/io/gnuplot.hpp"

#include <gtest/gtest.h>

namespace hopsim {
namespace {

TEST(GnuplotQuote, QuotesAndBackslashesAreEscaped) {
  EXPECT_EQ(gnuplot_quote("speed (m/s)"), "\"speed (m/s)\"");
  EXPECT_EQ(gnuplot_quote("a \"b\" c\\d"), "\"a \\\"b\\\" c\\\\d\"");
  EXPECT_EQ(gnuplot_quote(""), "\"\"");
}

TEST(GnuplotScriptPath, TheScriptSitsBesideTheFigure) {
  EXPECT_EQ(gnuplot_script_path("out/run.png"), "out/run.gp");
  EXPECT_EQ(gnuplot_script_path("map"), "map.gp");
  EXPECT_EQ(gnuplot_script_path("a.b/figure.jpeg"), "a.b/figure.jpeg.gp");
}

}  // namespace
}  // namespace hopsim
