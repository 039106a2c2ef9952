// The tunnel's cross-section in its own plane, which is vertical and
// perpendicular to the centreline: lateral offset l [m, positive to the left]
// and height h above the invert, the lowest point of the lining [m].
//
// Circular: a circle of radius R = diameter / 2 centred at h = R.
// Horseshoe (standard profile, span 2r): a crown semicircle of radius r centred
// on the springline at h = r; below it two side arcs of radius 2r, each centred
// on the opposite end of the springline; and an invert arc of radius 2r centred
// at h = 2r on the centreline. Height = span = 2r; the sides meet the invert at
// |l| = r (sqrt(7) - 1) / 2, h = r (3 - sqrt(7)) / 2.
//
// The floor is the silt surface (flat at h = silt depth) where the silt covers
// the invert, and the invert itself within `kFloorInvertDeg` of level
// (circular) or the invert arc (horseshoe); the lining above the floor is wall.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "components/sim_world/world.h"

namespace flisp::sim {

class SectionProfile {
 public:
  /// The uncovered invert counts as floor up to this inclination (circular section).
  static constexpr double kFloorInvertDeg = 30.0;

  /// `section` as checked by the world file reader (diameter > 0, silt below the axis).
  explicit SectionProfile(const CrossSection& section);

  /// Half the width at the springline: R (circular) or r (horseshoe).
  double half_width_m() const { return half_width_m_; }
  /// Crown above the invert: the diameter (circular) or the span (horseshoe).
  double height_m() const { return 2.0 * half_width_m_; }
  /// Centre of the circle (circular) or the crown semicircle (horseshoe) above the invert.
  double axis_height_m() const { return half_width_m_; }
  double silt_m() const { return section_.silt_depth_m; }
  /// Lateral extent of the floor: |l| <= this.
  double floor_half_width_m() const { return floor_half_width_m_; }

  /// The lining's lowest and highest points at a lateral offset (|l| clamped to the half width).
  double invert_height(double lateral_m) const;
  double crown_height(double lateral_m) const;
  /// What the vehicles stand on: the invert or the silt surface, whichever is higher.
  double floor_height(double lateral_m) const;
  /// d floor_height / d lateral.
  double floor_slope(double lateral_m) const;

  bool inside_lining(const Eigen::Vector2d& lateral_height) const;

  struct Nearest {
    double distance_m = 0.0;  ///< signed: positive in free space
    Eigen::Vector2d point;    ///< on the lining or the floor
    bool on_floor = false;
  };
  /// The nearest point of the lining or the floor to (l, h).
  Nearest nearest_boundary(const Eigen::Vector2d& lateral_height) const;

  /// The boundary of free space as a closed polygon of (l, h) points: first the
  /// floor from l = -floor_half_width to +floor_half_width (including every
  /// lateral in `floor_breaks` inside it), then the wall over the crown back to
  /// the start. Edges [0, floor_edges) are floor. About `sides` points in all.
  struct Ring {
    std::vector<Eigen::Vector2d> points;
    int floor_edges = 0;
  };
  Ring ring(int sides, const std::vector<double>& floor_breaks) const;

 private:
  // A circular arc of the lining in the (l, h) plane, counter-clockwise from start to end.
  struct Arc {
    Eigen::Vector2d centre;
    double radius = 0.0;
    double start_rad = 0.0;
    double end_rad = 0.0;
    double length_m() const { return radius * (end_rad - start_rad); }
  };
  // Arc-length position along the lining (from the first arc's start) of a lining point.
  double lining_position(const Eigen::Vector2d& point) const;
  Eigen::Vector2d lining_point(double position_m) const;
  double lining_length_m() const;

  CrossSection section_;
  double half_width_m_ = 0.0;
  double floor_half_width_m_ = 0.0;
  double silt_half_width_m_ = 0.0;  ///< of the silt surface; 0 without silt
  std::vector<Arc> arcs_;  ///< counter-clockwise, closed
};

}  // namespace flisp::sim
