#include "components/sim_world/centreline.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace flisp::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Vector2d direction(double heading_rad) {
  return {std::cos(heading_rad), std::sin(heading_rad)};
}

// Left of the direction of travel.
Eigen::Vector2d left_normal(double heading_rad) {
  return {-std::sin(heading_rad), std::cos(heading_rad)};
}

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

}  // namespace

Centreline::Centreline(const std::vector<Segment>& segments, double slope) : slope_(slope) {
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
  double heading = 0.0;
  for (const Segment& segment : segments) {
    Piece piece{segment, length_m_, point, heading};
    point = point_on(piece, segment.length_m);
    heading = heading_on(piece, segment.length_m);
    length_m_ += segment.length_m;
    pieces_.push_back(piece);
  }
  end_point_ = point;
  end_heading_rad_ = heading;
}

const Centreline::Piece& Centreline::piece_at(double station_m) const {
  // The last piece starting at or before the station.
  auto it = std::upper_bound(pieces_.begin(), pieces_.end(), station_m,
                             [](double s, const Piece& p) { return s < p.station_m; });
  return it == pieces_.begin() ? pieces_.front() : *(it - 1);
}

Eigen::Vector2d Centreline::point_on(const Piece& piece, double local_m) {
  if (!piece.is_arc()) return piece.start + local_m * direction(piece.heading_rad);
  const double sign = piece.turn_sign();
  const double radius = piece.segment.radius_m;
  const Eigen::Vector2d centre = piece.start + sign * radius * left_normal(piece.heading_rad);
  return centre - sign * radius * left_normal(heading_on(piece, local_m));
}

double Centreline::heading_on(const Piece& piece, double local_m) {
  if (!piece.is_arc()) return piece.heading_rad;
  return piece.heading_rad + piece.turn_sign() * local_m / piece.segment.radius_m;
}

Eigen::Vector2d Centreline::plan_point(double station_m) const {
  if (station_m <= 0.0) return station_m * direction(0.0);
  if (station_m >= length_m_) {
    return end_point_ + (station_m - length_m_) * direction(end_heading_rad_);
  }
  const Piece& piece = piece_at(station_m);
  return point_on(piece, station_m - piece.station_m);
}

double Centreline::heading_rad(double station_m) const {
  if (station_m <= 0.0) return 0.0;
  if (station_m >= length_m_) return end_heading_rad_;
  const Piece& piece = piece_at(station_m);
  return heading_on(piece, station_m - piece.station_m);
}

Eigen::Vector2d Centreline::plan_tangent(double station_m) const {
  return direction(heading_rad(station_m));
}

double Centreline::curvature(double station_m) const {
  if (station_m < 0.0 || station_m > length_m_) return 0.0;
  const Piece& piece = piece_at(station_m);
  return piece.is_arc() ? piece.turn_sign() / piece.segment.radius_m : 0.0;
}

Eigen::Vector3d Centreline::to_world(double station_m, double lateral_m, double height_m) const {
  const Eigen::Vector2d plan =
      plan_point(station_m) + lateral_m * left_normal(heading_rad(station_m));
  return {plan.x(), plan.y(), slope_ * station_m + height_m};
}

Centreline::Candidate Centreline::project_on(const Piece& piece, const Eigen::Vector2d& plan) {
  if (!piece.is_arc()) {
    const double length = piece.segment.length_m;
    const Eigen::Vector2d offset = plan - piece.start;
    const double along = offset.dot(direction(piece.heading_rad));
    const double lateral = offset.dot(left_normal(piece.heading_rad));
    const double clamped = std::clamp(along, 0.0, length);
    return {std::hypot(along - clamped, lateral), {piece.station_m + clamped, lateral}};
  }
  const double sign = piece.turn_sign();
  const double radius = piece.segment.radius_m;
  const double angle = piece.segment.angle_rad;
  const Eigen::Vector2d centre = piece.start + sign * radius * left_normal(piece.heading_rad);
  const Eigen::Vector2d from_centre = plan - centre;
  const Eigen::Vector2d to_start = piece.start - centre;
  // Angle swept from the arc's start to the point, in the direction of travel,
  // in a window centred on the arc so that long arcs do not wrap early.
  double swept = sign * std::atan2(cross(to_start, from_centre), to_start.dot(from_centre));
  const double gap = 2.0 * kPi - angle;
  if (swept < -0.5 * gap) swept += 2.0 * kPi;
  const double clamped = std::clamp(swept, 0.0, angle);
  const double lateral = sign * (radius - from_centre.norm());
  const double distance = (plan - point_on(piece, clamped * radius)).norm();
  return {distance, {piece.station_m + clamped * radius, lateral}};
}

Centreline::Projection Centreline::project(const Eigen::Vector2d& plan) const {
  Candidate best{std::numeric_limits<double>::infinity(), {}};
  for (const Piece& piece : pieces_) {
    const Candidate candidate = project_on(piece, plan);
    if (candidate.distance_m < best.distance_m) best = candidate;
  }
  // The straight extensions before the start and after the end.
  const double before = plan.dot(direction(0.0));
  if (before < 0.0) {
    const Candidate candidate{std::abs(plan.dot(left_normal(0.0))),
                              {before, plan.dot(left_normal(0.0))}};
    if (candidate.distance_m < best.distance_m) best = candidate;
  }
  const Eigen::Vector2d from_end = plan - end_point_;
  const double after = from_end.dot(direction(end_heading_rad_));
  if (after > 0.0) {
    const double lateral = from_end.dot(left_normal(end_heading_rad_));
    const Candidate candidate{std::abs(lateral), {length_m_ + after, lateral}};
    if (candidate.distance_m < best.distance_m) best = candidate;
  }
  return best.projection;
}

}  // namespace flisp::sim
