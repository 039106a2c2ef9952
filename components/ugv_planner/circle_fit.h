// Circle fits for stage 1's tunnel cross-section (the R_pipe of the paper's
// section IV-A): an algebraic least-squares fit, and a robust consensus fit for
// crops in which not every point is wall (a gate face across the tunnel, a person
// or the UAV beside the vehicle, another vehicle).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace flisp::ugv {

struct Circle {
  bool ok = false;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 0.0;
};

/// Algebraic (Kasa) fit: min sum (u^2 + v^2 + D u + E v + F)^2, on the points
/// whose `mask` entry is nonzero (all points when `mask` is empty). Not ok with
/// fewer than 3 points or collinear ones.
Circle fit_circle(const std::vector<Eigen::Vector2d>& points,
                  const std::vector<std::uint8_t>& mask = {});

/// The circle of start's radius nearest the masked points (least squares of the
/// radial residuals, Gauss-Newton from start's centre). Not ok with fewer than 3.
Circle fit_circle_of_radius(const std::vector<Eigen::Vector2d>& points,
                            const std::vector<std::uint8_t>& mask, const Circle& start);

/// The circle through three points; not ok when they are (nearly) collinear.
Circle circle_through(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                      const Eigen::Vector2d& c);

/// The two circles of radius `radius` through two points (the centre on either
/// side of the chord); none when the points coincide or lie more than 2 radius apart.
std::vector<Circle> circles_of_radius_through(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                              double radius);

/// What the consensus fit looks for.
struct ConsensusCircleParams {
  double inlier_tolerance_m = 0.1;  ///< |distance from the centre - radius| of an inlier
  /// > 0: candidates of this radius through two points (a known tunnel diameter;
  /// a quarter of the crop on the walls is then found in a few draws); 0: through
  /// three points, radius in [min_radius_m, max_radius_m].
  double fixed_radius_m = 0.0;
  double min_radius_m = 0.0;
  double max_radius_m = 0.0;
  std::size_t samples = 64;  ///< candidate draws (deterministic)
  std::uint64_t seed = 1;
  /// Only circles containing this point are candidates (the sensor inside the tunnel).
  Eigen::Vector2d inside = Eigen::Vector2d::Zero();
};

struct ConsensusCircle {
  Circle circle;                     ///< refitted (fit_circle) on the inliers
  std::vector<std::uint8_t> inlier;  ///< per point, 1 within the tolerance of `circle`
  std::size_t inliers = 0;
  std::size_t inliers_low = 0;   ///< of them, u at or below the centre's (right wall)
  std::size_t inliers_high = 0;  ///< u above it (left wall)
  double rms_m = 0.0;  ///< of the inliers' radial residuals
};

/// RANSAC: the candidate circle (three points, or two and the fixed radius) with
/// the most points within inlier_tolerance_m on its less-populated side (u below
/// or above its centre: a tunnel seen from inside has walls on both sides, a
/// circle through one wall and the clutter beside it does not), then the most in
/// all, among `samples` seeded draws; then two rounds of a least-squares refit on
/// its inliers (fit_circle, or fit_circle_of_radius for a fixed radius) and
/// re-selection, each kept only if it holds the consensus. Deterministic for a
/// seed. circle.ok is false when no candidate qualified.
ConsensusCircle fit_circle_consensus(const std::vector<Eigen::Vector2d>& points,
                                     const ConsensusCircleParams& params);

/// RMS of |distance from the centre - radius| over the masked points (all when
/// `mask` is empty); 0 when there are none.
double radial_rms_m(const std::vector<Eigen::Vector2d>& points, const Circle& circle,
                    const std::vector<std::uint8_t>& mask = {});

}  // namespace flisp::ugv
