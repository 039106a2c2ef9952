#include "components/baseline_planners/inflation.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace flisp::baseline {

namespace {

constexpr double kFar = 1e20;  // squared distance in cells standing for "no obstacle"

// One-dimensional squared distance transform of f (n samples, stride apart in
// `data`), in place: d(q) = min_p (q - p)^2 + f(p). Felzenszwalb & Huttenlocher,
// "Distance Transforms of Sampled Functions", Theory of Computing 8 (2012).
void transform_line(double* data, int n, int stride, std::vector<double>& f, std::vector<int>& v,
                    std::vector<double>& z) {
  auto at = [](auto& values, int i) -> auto& { return values[static_cast<std::size_t>(i)]; };
  for (int i = 0; i < n; ++i) at(f, i) = data[static_cast<std::ptrdiff_t>(i) * stride];
  // The lower envelope: parabola v[j] is lowest over [z[j], z[j + 1]).
  auto intersection = [&](int q, int p) {
    return ((at(f, q) + double(q) * q) - (at(f, p) + double(p) * p)) / (2.0 * (q - p));
  };
  int k = 0;
  at(v, 0) = 0;
  at(z, 0) = -std::numeric_limits<double>::infinity();
  at(z, 1) = std::numeric_limits<double>::infinity();
  for (int q = 1; q < n; ++q) {
    double s = intersection(q, at(v, k));
    while (s <= at(z, k)) {  // z[0] = -inf ends it
      --k;
      s = intersection(q, at(v, k));
    }
    ++k;
    at(v, k) = q;
    at(z, k) = s;
    at(z, k + 1) = std::numeric_limits<double>::infinity();
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (at(z, k + 1) < q) ++k;
    const int p = at(v, k);
    data[static_cast<std::ptrdiff_t>(q) * stride] = double(q - p) * (q - p) + at(f, p);
  }
}

}  // namespace

InflatedGrid inflate_obstacles(const std::vector<std::uint8_t>& occupied, const GridGeometry& grid,
                               double radius_m) {
  InflatedGrid result;
  std::vector<double> squared(grid.size());
  for (std::size_t i = 0; i < squared.size(); ++i) squared[i] = occupied[i] != 0 ? 0.0 : kFar;

  const int longest = std::max(grid.cols, grid.rows);
  std::vector<double> f(static_cast<std::size_t>(longest));
  std::vector<int> v(static_cast<std::size_t>(longest));
  std::vector<double> z(static_cast<std::size_t>(longest) + 1);
  for (int col = 0; col < grid.cols; ++col) {
    transform_line(squared.data() + col, grid.rows, grid.cols, f, v, z);
  }
  for (int row = 0; row < grid.rows; ++row) {
    transform_line(squared.data() + static_cast<std::size_t>(row) * grid.cols, grid.cols, 1, f, v,
                   z);
  }

  result.clearance_m.resize(grid.size());
  result.blocked.resize(grid.size());
  for (std::size_t i = 0; i < squared.size(); ++i) {
    const double cells2 = squared[i];
    const float clearance = cells2 >= kFar
                                ? std::numeric_limits<float>::infinity()
                                : static_cast<float>(std::sqrt(cells2) * grid.resolution_m);
    result.clearance_m[i] = clearance;
    const bool blocked = clearance <= radius_m;
    result.blocked[i] = blocked ? 1 : 0;
    result.blocked_cells += blocked ? 1 : 0;
  }
  return result;
}

}  // namespace flisp::baseline
