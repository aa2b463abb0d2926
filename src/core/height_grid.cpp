#include "hopsim/core/height_grid.hpp"

#include <algorithm>
#include <cmath>

namespace hopsim {

double HeightGrid::height(double x, double y) const {
  const double u = std::clamp((x - x0) / dx, 0.0, static_cast<double>(nx - 1));
  const double v = std::clamp((y - y0) / dy, 0.0, static_cast<double>(ny - 1));
  const int i = std::min(static_cast<int>(u), nx - 2);
  const int j = std::min(static_cast<int>(v), ny - 2);
  const double fu = u - i, fv = v - j;
  const double low = at(i, j) * (1 - fu) + at(i + 1, j) * fu;
  const double high = at(i, j + 1) * (1 - fu) + at(i + 1, j + 1) * fu;
  return low * (1 - fv) + high * fv;
}

}  // namespace hopsim
