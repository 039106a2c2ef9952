// Stage 2 of the FLISP UGV planner (paper section IV-A-1, eq. 3-5): the dynamic
// step, the bins along the tunnel and the left and right boundary point of each
// bin, with the edge-continuity stop that detects occlusion.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "components/ugv_planner/cloud_view.h"
#include "components/ugv_planner/stage_params.h"

namespace flisp::ugv {

/// Eq. (3): the bin step (m) for a yaw (rad) relative to the tunnel,
///   c1 (1 - |yaw|/c2)^kappa + lambda |yaw|^3   for |yaw| <= c2,
///   c3 + mu (|yaw| - c2)                       otherwise,
/// Finer bins when the LiDAR looks across the tunnel. Eq. (1) gives |yaw| <= pi/2,
/// over which UgvPlannerParams::validate() keeps the step in [step_min_m, horizon_m].
double dynamic_step_m(double yaw_rad, const BinningParams& params);

/// A boundary point of one bin (aligned frame, metres).
struct EdgePoint {
  bool valid = false;
  double x_m = 0.0;
  double y_m = 0.0;
  double z_m = 0.0;
};

/// Eq. (4)-(5): bin j holds the points with j * step <= x < (j + 1) * step (the paper
/// counts j from 1), j < ceil(horizon / step). Only points in the height band
/// [band_min_z_m, band_max_z_m] are boundary candidates (BinningParams::
/// edge_band_half_height_m says why). The paper's eq. (5) calls argmin y "p^L"; our y
/// points left, so the left wall is the point of largest y and the right wall the
/// point of smallest y.
struct BoundaryBins {
  double step_m = 0.0;
  double band_min_z_m = 0.0;
  double band_max_z_m = 0.0;
  std::vector<EdgePoint> left;             ///< per bin, largest y
  std::vector<EdgePoint> right;            ///< per bin, smallest y
  std::vector<std::uint32_t> band_points;  ///< per bin, candidates seen
  /// First bin discarded by the continuity stop (size() when the edge never stopped).
  std::size_t left_stop_bin = 0;
  std::size_t right_stop_bin = 0;

  std::size_t size() const { return left.size(); }
  /// Centre of bin j along x.
  double bin_centre_x_m(std::size_t j) const { return (static_cast<double>(j) + 0.5) * step_m; }
};

/// One pass over the cloud: rotate into the aligned frame (`aligned_from_lidar`,
/// q_d of eq. 2), bin along x, keep the extreme-y points of each bin's band.
/// Points that are not finite or outside the input range limits are skipped. The
/// stop bins are set to size(); call apply_edge_continuity() next.
/// Precondition: step_m > 0.
BoundaryBins bin_boundaries(const CloudView& cloud, const Eigen::Quaterniond& aligned_from_lidar,
                            double step_m, double band_min_z_m, double band_max_z_m,
                            const BinningParams& params, const InputCheckParams& limits);

/// Makes each bin's extremes the two walls' boundary points. Without this a bin in
/// which only one wall is in view (the other below the field of view, or occluded in
/// a curve) would report that wall as both its left and its right boundary.
///  - Each point is first moved out (away from the axis) to the widest chord of the
///    circular section at its height: dz from the axis height (the band's middle),
///    it lies R - sqrt(R^2 - dz^2) inside it, up to 7.7 cm at the band's edge
///    (1 m) in a 13 m tunnel.
///  - The walls beside the LiDAR, from stage 1's cross-section (y = axis_y_m +-
///    radius_m at x = 0), become bin 0's boundary points when bin 0 has none: the
///    near field, which the band does not reach, is anchored instead of extrapolated.
///  - Walking outwards, a bin whose two extremes are less than radius_m apart in y
///    shows one wall only; it is kept on the side whose expected position is nearer
///    (a wall's last point, or while it is out of view the other wall's last point
///    shifted by the last separation seen), and the other side is marked empty.
void assign_walls(BoundaryBins& bins, double axis_y_m, double radius_m);

/// The edge-continuity stop on one edge: walking outwards from the first valid bin,
/// the first point whose y differs from the edge's trend by more than max_jump_m
/// times the number of bins since the previous valid point invalidates itself and
/// every later bin. The trend is the line through the previous valid point and the
/// latest one at least min_trend_baseline_m before it in x (the previous point's y
/// while there is none): the prototype compared with
/// the previous point's y, which also stops the walls of a bend once their slope
/// times the step exceeds max_jump_m (a 60 m radius 20 m ahead), while occlusion
/// jumps by metres off any trend (the far wall shows behind the near one).
/// Returns the stop bin (edge.size() when it never stops).
std::size_t stop_at_edge_jump(std::vector<EdgePoint>& edge, double max_jump_m,
                              double min_trend_baseline_m);

/// stop_at_edge_jump() on both edges, the trend's baseline a bin step, recording the
/// stop bins.
void apply_edge_continuity(BoundaryBins& bins, double max_jump_m);

}  // namespace flisp::ugv
