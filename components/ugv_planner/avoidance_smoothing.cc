#include "components/ugv_planner/avoidance_smoothing.h"

#include <algorithm>
#include <limits>

#include "components/ugv_planner/param_check.h"

namespace flisp::ugv {

std::string AvoidanceSmoothingParams::validate() const {
  ParamCheck check("smoothing");
  check.count("blend_radius_points", blend_radius_points, 0, 50);
  check.count("fade_points", fade_points, 0, 1000);
  return check.message();
}

std::vector<double> blend_offsets(std::size_t n, const std::vector<PinnedStretch>& pins,
                                  std::size_t radius) {
  constexpr std::size_t kFar = std::numeric_limits<std::size_t>::max();
  std::vector<double> offsets(n, 0.0);
  std::vector<std::size_t> distance(n, kFar);  // to the nearest stretch (0: pinned)
  std::vector<double> sum(n, 0.0);
  std::vector<std::size_t> count(n, 0);
  const auto offer = [&](std::size_t i, std::size_t k, double offset) {
    if (k > distance[i]) return;
    if (k < distance[i]) {
      distance[i] = k;
      sum[i] = 0.0;
      count[i] = 0;
    }
    sum[i] += offset;
    ++count[i];
  };
  for (const PinnedStretch& pin : pins) {
    if (pin.first >= n || pin.first > pin.last) continue;
    const std::size_t last = std::min(pin.last, n - 1);
    for (std::size_t i = pin.first; i <= last; ++i) offer(i, 0, pin.offset_m);
    for (std::size_t k = 1; k <= radius; ++k) {
      if (pin.first >= k) offer(pin.first - k, k, pin.offset_m);
      if (last + k < n) offer(last + k, k, pin.offset_m);
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (count[i] == 0) continue;
    const double weight =
        static_cast<double>(radius + 1 - distance[i]) / static_cast<double>(radius + 1);
    offsets[i] = weight * sum[i] / static_cast<double>(count[i]);
  }
  return offsets;
}

std::vector<double> savitzky_golay5(const std::vector<double>& values) {
  std::vector<double> out = values;
  for (std::size_t i = 2; i + 2 < values.size(); ++i) {
    out[i] = (-3.0 * values[i - 2] + 12.0 * values[i - 1] + 17.0 * values[i] +
              12.0 * values[i + 1] - 3.0 * values[i + 2]) /
             35.0;
  }
  return out;
}

std::vector<double> smooth_avoidance_offsets(std::size_t n, const std::vector<PinnedStretch>& pins,
                                             std::size_t checked_points,
                                             const AvoidanceSmoothingParams& params) {
  const bool usable = params.validate().empty();
  const std::size_t radius = usable ? params.blend_radius_points : 2;
  std::vector<double> offsets = blend_offsets(n, pins, radius);
  if (!usable || !params.savitzky_golay) return offsets;
  std::vector<bool> pinned(n, false);
  for (const PinnedStretch& pin : pins)
    for (std::size_t i = pin.first; i <= pin.last && i < n; ++i) pinned[i] = true;
  const std::vector<double> smoothed = savitzky_golay5(offsets);
  const std::size_t checked = std::min(checked_points, n);
  const std::size_t fade = std::min(params.fade_points, n - checked);
  for (std::size_t i = 0; i < checked + fade; ++i) {
    if (pinned[i]) continue;
    const double f = i < checked ? 1.0
                                 : 1.0 - static_cast<double>(i - checked + 1) /
                                             static_cast<double>(fade + 1);
    offsets[i] += f * (smoothed[i] - offsets[i]);
  }
  return offsets;
}

}  // namespace flisp::ugv
