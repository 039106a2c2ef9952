#include "components/sim_world/section_profile.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace flisp::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;
// Lateral offsets closer than this are one floor vertex.
constexpr double kSameLateralM = 1e-6;

double sqrt_clamped(double x) { return std::sqrt(std::max(x, 0.0)); }

// Where the horseshoe's side arcs meet its invert arc, for r = 1.
const double kHorseshoeJunctionLateral = 0.5 * (std::sqrt(7.0) - 1.0);
const double kHorseshoeJunctionHeight = 0.5 * (3.0 - std::sqrt(7.0));

}  // namespace

SectionProfile::SectionProfile(const CrossSection& section)
    : section_(section), half_width_m_(0.5 * section.diameter_m) {
  const double r = half_width_m_;
  if (section.shape == CrossSection::Shape::kCircular) {
    arcs_.push_back({{0.0, r}, r, -0.5 * kPi, 1.5 * kPi});
    floor_half_width_m_ = r * std::sin(kFloorInvertDeg * kPi / 180.0);
  } else {
    const double jl = kHorseshoeJunctionLateral * r;
    const double jh = kHorseshoeJunctionHeight * r;
    const double side_start = std::atan2(jh - r, jl + r);  // below the springline, < 0
    arcs_.push_back({{0.0, 2.0 * r}, 2.0 * r, std::atan2(jh - 2.0 * r, -jl),
                     std::atan2(jh - 2.0 * r, jl)});
    arcs_.push_back({{-r, r}, 2.0 * r, side_start, 0.0});
    arcs_.push_back({{0.0, r}, r, 0.0, kPi});
    arcs_.push_back({{r, r}, 2.0 * r, kPi, kPi - side_start});
    floor_half_width_m_ = jl;
  }
  if (silt_m() > 0.0) {
    // Half the width of the silt surface: where the invert rises to it.
    double below = 0.0, above = half_width_m_;
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (below + above);
      (invert_height(mid) < silt_m() ? below : above) = mid;
    }
    silt_half_width_m_ = below;
    floor_half_width_m_ = std::max(floor_half_width_m_, below);
  }
}

double SectionProfile::invert_height(double lateral_m) const {
  const double r = half_width_m_;
  const double a = std::min(std::abs(lateral_m), r);
  if (section_.shape == CrossSection::Shape::kCircular) return r - sqrt_clamped(r * r - a * a);
  if (a <= kHorseshoeJunctionLateral * r) return 2.0 * r - sqrt_clamped(4.0 * r * r - a * a);
  return r - sqrt_clamped(4.0 * r * r - (a + r) * (a + r));
}

double SectionProfile::crown_height(double lateral_m) const {
  const double r = half_width_m_;
  const double a = std::min(std::abs(lateral_m), r);
  return r + sqrt_clamped(r * r - a * a);
}

double SectionProfile::floor_height(double lateral_m) const {
  return std::max(invert_height(lateral_m), silt_m());
}

double SectionProfile::floor_slope(double lateral_m) const {
  if (invert_height(lateral_m) <= silt_m()) return 0.0;
  constexpr double kSteepest = 1e6;  // the lining is vertical at the springline
  const double r = half_width_m_;
  const double sign = lateral_m < 0.0 ? -1.0 : 1.0;
  const double a = std::min(std::abs(lateral_m), r);
  // dh/da of the arc centred at (c, k) of radius rho below its centre: (a - c) / sqrt(rho^2 - (a - c)^2).
  auto lower_arc_slope = [&](double c, double rho) {
    const double root = sqrt_clamped(rho * rho - (a - c) * (a - c));
    return root * kSteepest < std::abs(a - c) ? kSteepest : (a - c) / root;
  };
  double slope = 0.0;
  if (section_.shape == CrossSection::Shape::kCircular) {
    slope = lower_arc_slope(0.0, r);
  } else if (a <= kHorseshoeJunctionLateral * r) {
    slope = lower_arc_slope(0.0, 2.0 * r);
  } else {
    slope = lower_arc_slope(-r, 2.0 * r);
  }
  return sign * slope;
}

bool SectionProfile::inside_lining(const Eigen::Vector2d& p) const {
  const double r = half_width_m_;
  const double l = p.x(), h = p.y();
  auto in_disc = [&](double cl, double ch, double rho) {
    return (l - cl) * (l - cl) + (h - ch) * (h - ch) <= rho * rho;
  };
  if (section_.shape == CrossSection::Shape::kCircular) return in_disc(0.0, r, r);
  if (h >= r) return in_disc(0.0, r, r);
  return in_disc(-r, r, 2.0 * r) && in_disc(r, r, 2.0 * r) && in_disc(0.0, 2.0 * r, 2.0 * r);
}

SectionProfile::Nearest SectionProfile::nearest_boundary(const Eigen::Vector2d& p) const {
  Nearest best;
  double best_distance = std::numeric_limits<double>::infinity();
  for (const Arc& arc : arcs_) {
    const Eigen::Vector2d offset = p - arc.centre;
    double angle = std::atan2(offset.y(), offset.x());
    while (angle < arc.start_rad) angle += 2.0 * kPi;
    Eigen::Vector2d point;
    if (angle <= arc.end_rad) {
      point = arc.centre + arc.radius * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    } else {
      const Eigen::Vector2d start =
          arc.centre + arc.radius * Eigen::Vector2d(std::cos(arc.start_rad), std::sin(arc.start_rad));
      const Eigen::Vector2d end =
          arc.centre + arc.radius * Eigen::Vector2d(std::cos(arc.end_rad), std::sin(arc.end_rad));
      point = (p - start).norm() < (p - end).norm() ? start : end;
    }
    const double distance = (p - point).norm();
    if (distance < best_distance) {
      best_distance = distance;
      best.point = point;
    }
  }
  best.distance_m = inside_lining(p) ? best_distance : -best_distance;
  best.on_floor = std::abs(best.point.x()) <= floor_half_width_m_ && best.point.y() < axis_height_m();
  if (silt_m() > 0.0 && p.y() - silt_m() < best.distance_m) {
    best.distance_m = p.y() - silt_m();
    best.point = {p.x(), silt_m()};
    best.on_floor = true;
  }
  return best;
}

double SectionProfile::lining_length_m() const {
  double length = 0.0;
  for (const Arc& arc : arcs_) length += arc.length_m();
  return length;
}

double SectionProfile::lining_position(const Eigen::Vector2d& point) const {
  double before = 0.0, best_position = 0.0;
  double best_error = std::numeric_limits<double>::infinity();
  for (const Arc& arc : arcs_) {
    const Eigen::Vector2d offset = point - arc.centre;
    double angle = std::atan2(offset.y(), offset.x());
    while (angle < arc.start_rad) angle += 2.0 * kPi;
    const double clamped = std::min(angle, arc.end_rad);
    const Eigen::Vector2d on_arc =
        arc.centre + arc.radius * Eigen::Vector2d(std::cos(clamped), std::sin(clamped));
    const double error = (on_arc - point).norm();
    if (error < best_error) {
      best_error = error;
      best_position = before + arc.radius * (clamped - arc.start_rad);
    }
    before += arc.length_m();
  }
  return best_position;
}

Eigen::Vector2d SectionProfile::lining_point(double position_m) const {
  const double total = lining_length_m();
  position_m = std::fmod(std::fmod(position_m, total) + total, total);
  for (const Arc& arc : arcs_) {
    if (position_m <= arc.length_m()) {
      const double angle = arc.start_rad + position_m / arc.radius;
      return arc.centre + arc.radius * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    }
    position_m -= arc.length_m();
  }
  const Arc& last = arcs_.back();
  return last.centre + last.radius * Eigen::Vector2d(std::cos(last.end_rad), std::sin(last.end_rad));
}

SectionProfile::Ring SectionProfile::ring(int sides, const std::vector<double>& floor_breaks) const {
  const double e = floor_half_width_m_;
  const Eigen::Vector2d right_edge(e, floor_height(e));
  const Eigen::Vector2d left_edge(-e, floor_height(-e));
  const double wall_start = lining_position(right_edge);
  double wall_end = lining_position(left_edge);
  if (wall_end <= wall_start) wall_end += lining_length_m();
  const double wall_length = wall_end - wall_start;

  const int floor_intervals = std::max(
      4, static_cast<int>(std::lround(sides * 2.0 * e / (2.0 * e + wall_length))));
  const int wall_intervals = std::max(8, sides - floor_intervals);

  std::vector<double> laterals;
  for (int i = 0; i <= floor_intervals; ++i) laterals.push_back(-e + 2.0 * e * i / floor_intervals);
  for (double l : floor_breaks) {
    if (std::abs(l) < e) laterals.push_back(l);
  }
  if (silt_half_width_m_ > 0.0 && silt_half_width_m_ < e) {
    // Where the flat silt meets the uncovered invert: a kink of the floor.
    laterals.push_back(silt_half_width_m_);
    laterals.push_back(-silt_half_width_m_);
  }
  std::sort(laterals.begin(), laterals.end());
  laterals.erase(std::unique(laterals.begin(), laterals.end(),
                             [](double a, double b) { return b - a < kSameLateralM; }),
                 laterals.end());

  Ring result;
  for (double l : laterals) result.points.emplace_back(l, floor_height(l));
  result.points.back() = right_edge;  // exactly the lining point the wall starts from
  result.points.front() = left_edge;
  result.floor_edges = static_cast<int>(result.points.size()) - 1;
  for (int i = 1; i < wall_intervals; ++i) {
    result.points.push_back(lining_point(wall_start + wall_length * i / wall_intervals));
  }
  return result;
}

}  // namespace flisp::sim
