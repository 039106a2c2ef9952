// The tunnel's floor centreline: a chain of straight and arc segments in plan
// view (world.h), with the floor rising by `slope` per metre of station.
// Beyond both ends it continues straight along the end tangents, so every
// station and every plan-view point has an answer.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "components/sim_world/world.h"

namespace flisp::sim {

class Centreline {
 public:
  /// `segments` as checked by the world file reader (lengths > 0, arcs with radius and angle).
  Centreline(const std::vector<Segment>& segments, double slope);

  double length_m() const { return length_m_; }

  Eigen::Vector2d plan_point(double station_m) const;
  /// Unit plan-view direction of travel.
  Eigen::Vector2d plan_tangent(double station_m) const;
  double heading_rad(double station_m) const;
  /// Signed curvature [1/m], positive on left turns, 0 on straights and beyond the ends.
  double curvature(double station_m) const;

  /// World point at a station and lateral offset, `height_m` above the floor
  /// centreline's level there (slope * station).
  Eigen::Vector3d to_world(double station_m, double lateral_m, double height_m) const;

  struct Projection {
    double station_m = 0.0;
    double lateral_m = 0.0;
  };
  /// Plan-view projection onto the nearest segment (or the straight extension
  /// beyond an end).
  Projection project(const Eigen::Vector2d& plan) const;

 private:
  struct Piece {
    Segment segment;
    double station_m = 0.0;  ///< at its start
    Eigen::Vector2d start;
    double heading_rad = 0.0;  ///< at its start
    double turn_sign() const { return segment.left ? 1.0 : -1.0; }
    bool is_arc() const { return segment.kind == Segment::Kind::kArc; }
  };
  struct Candidate {
    double distance_m;
    Projection projection;
  };

  const Piece& piece_at(double station_m) const;
  static Eigen::Vector2d point_on(const Piece& piece, double local_m);
  static double heading_on(const Piece& piece, double local_m);
  static Candidate project_on(const Piece& piece, const Eigen::Vector2d& plan);

  std::vector<Piece> pieces_;
  double length_m_ = 0.0;
  double slope_ = 0.0;
  Eigen::Vector2d end_point_;
  double end_heading_rad_ = 0.0;
};

}  // namespace flisp::sim
