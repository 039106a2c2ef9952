// Stage 3 of the FLISP UGV planner (paper section IV-A-1, eq. 6-8): is the tunnel
// ahead straight or curved, and the multi-level fit that infers the boundaries
// where the LiDAR does not see them (occlusion in curves, the near-field blind
// spot, holes such as water reflections, beyond the last return).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "components/ugv_planner/dynamic_binning.h"
#include "components/ugv_planner/stage_params.h"

namespace flisp::ugv {

enum class SegmentShape { straight, curved };
const char* to_string(SegmentShape shape);

/// Eq. (6)-(7) on one edge: slopes k_i = (y_{i+delta} - y_i) / (x_{i+delta} - x_i)
/// between points delta = max(1, round(slope_spacing_fraction * n)) apart, and their
/// (population) variance. Not valid with fewer than min_edge_points points or
/// min_slopes slopes. Points ordered by x.
struct SlopeVariance {
  bool valid = false;
  std::size_t points = 0;
  std::size_t spacing = 0;  ///< delta
  std::size_t slopes = 0;   ///< |K|
  double mean = 0.0;        ///< k-bar
  double variance = 0.0;    ///< sigma_K^2
};
SlopeVariance slope_variance(const std::vector<Eigen::Vector2d>& edge,
                             const CurvatureFitParams& params);

/// Curved when the slope variance of any edge that has one exceeds tau_curve;
/// straight otherwise (also when neither edge can be classified).
SegmentShape classify_segment(const SlopeVariance& left, const SlopeVariance& right,
                              const CurvatureFitParams& params);

/// Eq. (8): y(x) as a line (straight) or a polynomial of degree curve_degree
/// (curved), least squares solved by column-pivoting Householder QR on x scaled by
/// x_scale_m. Not valid with fewer than min_edge_points points.
struct EdgeModel {
  bool valid = false;
  int degree = 0;
  Eigen::VectorXd coefficients;  ///< alpha_0 .. alpha_d in powers of x / x_scale_m
  double x_scale_m = 1.0;
  double rms_m = 0.0;  ///< residual of the fitted points
  std::size_t points = 0;

  double value_m(double x_m) const;
  double slope(double x_m) const;              ///< dy/dx
  double second_derivative(double x_m) const;  ///< d^2y/dx^2
};
EdgeModel fit_edge(const std::vector<Eigen::Vector2d>& edge, SegmentShape shape,
                   const CurvatureFitParams& params, double x_scale_m);

/// Both boundaries, one point per bin from the first bin to the binning horizon (so
/// the two edges have the same count; the first path_points of them lie within
/// path_horizon_m, the rest pair the last path points across the tunnel in a bend):
/// the measured boundary point where the bin has a continuous one; in a gap between
/// measured points the cubic Hermite through them with the edge's slopes there (0
/// at bin 0: the aligned x runs along the walls beside the LiDAR, eq. 1); beyond
/// the measured run the edge continued from its last point along its slope there
/// with the model's (eq. 8) curvature. Each point has a weight for the centreline
/// (stage 4): 1 measured, exp(-(d / extrapolation_weight_length_m)^2) inferred at
/// a distance d from the nearest measured point. An edge without enough points for
/// a model is inferred from the opposite edge shifted by the tunnel diameter,
/// weight 0 (its measured points keep theirs); degraded unless the continuity stop
/// ended it (occluded in a bend, the designed case) after some measured points.
/// Without either model nothing can be planned.
struct FittedBoundaries {
  bool valid = false;
  std::string reason;   ///< why not valid
  std::string warning;  ///< what degrades the result, "" if nothing
  SegmentShape shape = SegmentShape::straight;
  SlopeVariance left_slopes;
  SlopeVariance right_slopes;
  EdgeModel left_model;
  EdgeModel right_model;
  bool left_from_opposite = false;
  bool right_from_opposite = false;
  std::vector<Eigen::Vector2d> left;   ///< E-bar^L, aligned frame (x, y)
  std::vector<Eigen::Vector2d> right;  ///< E-bar^R
  std::vector<bool> left_measured;     ///< per point: measured (true) or inferred
  std::vector<bool> right_measured;
  std::vector<double> left_weight;     ///< per point: how far the centreline trusts it
  std::vector<double> right_weight;
  std::size_t path_points = 0;  ///< the points (bins) within fit.path_horizon_m
  /// Mean width across the tunnel where both edges are measured (within the path
  /// horizon): left.y - right.y over the secant of the walls' mean slope; 0 if none.
  double mean_separation_m = 0.0;
};
/// The fallback when fit_boundaries() finds too few boundary points ahead (a sluice
/// gate hides the band at the axis height beyond it; silt or a blockage ahead):
/// both boundaries straight along the aligned x at axis_y_m +- radius_m, the walls
/// beside the vehicle from stage 1, one point per bin (path_points of them within
/// the path horizon). The points
/// are marked measured where the bin has a boundary point, all of weight 1. Valid,
/// with a warning.
FittedBoundaries straight_boundaries(const BoundaryBins& bins, double axis_y_m, double radius_m,
                                     const CurvatureFitParams& params);

FittedBoundaries fit_boundaries(const BoundaryBins& bins, double tunnel_diameter_m,
                                const CurvatureFitParams& params);

}  // namespace flisp::ugv
