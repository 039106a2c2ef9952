// Stage 8 of the FLISP UGV planner, after the optimum (paper Algorithm 2, "Apply
// smoothers"; shared/reference/flisp-parameters.md, row "after the optimum"): the lateral
// offsets of the path points, from the clusters' y_best to a smooth profile. Offsets only;
// lateral_avoidance.h turns them into points. Collinear pruning is path_pruning.h's.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace flisp::ugv {

struct AvoidanceSmoothingParams {
  /// Neighbours within this many points of a stretch are blended toward its offset with
  /// weight (radius + 1 - k) / (radius + 1) at distance k: 2/3 and 1/3 for the
  /// prototype's 2 (the stretch itself has 3/3).
  std::size_t blend_radius_points = 2;
  /// The 5-point Savitzky-Golay pass over the checked range (false: blend only).
  bool savitzky_golay = true;
  /// The pass fades out linearly over up to this many points after the checked range.
  std::size_t fade_points = 10;

  /// "" or e.g. "smoothing.blend_radius_points = 100 is outside [0, 50]".
  std::string validate() const;
};

/// Points first..last (inclusive) of the path are moved by offset_m (m, + left): they
/// carry a cluster's clearance and no smoother changes them.
struct PinnedStretch {
  std::size_t first = 0;
  std::size_t last = 0;
  double offset_m = 0.0;
};

/// Offsets of n points: pinned stretches at their offsets, their unpinned neighbours
/// within `radius` points at weight (radius + 1 - k) / (radius + 1) of the nearest
/// stretch's offset (two at the same distance: the mean of the two), all else 0.
/// Stretches beyond n are clipped.
std::vector<double> blend_offsets(std::size_t n, const std::vector<PinnedStretch>& pins,
                                  std::size_t radius);

/// The 5-point quadratic Savitzky-Golay kernel (-3, 12, 17, 12, -3) / 35 at every index
/// with two neighbours on each side (2 .. n-3); the two values at each end are copied.
/// Exact for polynomials up to degree 3.
std::vector<double> savitzky_golay5(const std::vector<double>& values);

/// The whole smoothing: blend_offsets(), then value_i + f_i (SG_i - value_i) with f = 1
/// on [0, checked_points), f = 1 - (k + 1) / (F + 1) on the k-th of the
/// F = min(fade_points, n - checked_points) points after it, 0 beyond and on pinned
/// points. Returns n offsets; invalid params give the blend alone. Never throws.
std::vector<double> smooth_avoidance_offsets(std::size_t n, const std::vector<PinnedStretch>& pins,
                                             std::size_t checked_points,
                                             const AvoidanceSmoothingParams& params);

}  // namespace flisp::ugv
