#include "components/uav_planner/reference_paths.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/Geometry>

namespace flisp::uav {

namespace {

Eigen::Vector3d horizontal(const Eigen::Vector3d& v, const Eigen::Vector3d& up) {
  return v - v.dot(up) * up;
}

// The horizontal length of a polyline.
double horizontal_length(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& unit_up) {
  double length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) {
    length += horizontal(points[i] - points[i - 1], unit_up).norm();
  }
  return length;
}

}  // namespace

std::string check_ugv_path(const std::vector<Eigen::Vector3d>& ugv_path,
                           const Eigen::Vector3d& up) {
  if (!up.allFinite() || up.norm() < 1e-6) {
    std::ostringstream out;
    out << "the up direction (" << up.x() << ", " << up.y() << ", " << up.z()
        << ") is not a finite non-zero vector";
    return out.str();
  }
  if (ugv_path.size() < 2) {
    return "the UGV path has " + std::to_string(ugv_path.size()) +
           " points; the UAV needs at least 2 to follow";
  }
  for (std::size_t i = 0; i < ugv_path.size(); ++i) {
    if (!ugv_path[i].allFinite()) {
      return "UGV path point " + std::to_string(i) + " is not finite";
    }
  }
  if (horizontal_length(ugv_path, up.normalized()) < 1e-3) return "the UGV path has no horizontal extent";
  return "";
}

std::string check_centreline(const std::vector<Eigen::Vector3d>& centreline,
                             const Eigen::Vector3d& up) {
  if (centreline.size() < 2) {
    return "the centreline has " + std::to_string(centreline.size()) +
           " points; P_h needs at least 2";
  }
  for (std::size_t i = 0; i < centreline.size(); ++i) {
    if (!centreline[i].allFinite()) return "centreline point " + std::to_string(i) + " is not finite";
  }
  if (!up.allFinite() || up.norm() < 1e-6) return "the up direction is not a finite non-zero vector";
  if (horizontal_length(centreline, up.normalized()) < 1e-3) return "the centreline has no horizontal extent";
  return "";
}

void build_reference_paths(const std::vector<Eigen::Vector3d>& ugv_path,
                           const Eigen::Vector3d& up, const ReferenceParams& params,
                           ReferencePaths& out) {
  out.up = up.normalized();
  out.points.clear();
  const double spacing = params.waypoint_spacing_m;
  auto add = [&](const Eigen::Vector3d& floor, double station, const Eigen::Vector3d& direction) {
    ReferencePoint p;
    p.floor = floor;
    p.lowest = floor + params.lowest_height_m * out.up;
    p.desired = floor + params.desired_height_m * out.up;
    p.tangent = direction;
    p.lateral = out.up.cross(direction);
    p.station_m = station;
    out.points.push_back(p);
  };
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
  double station = 0.0;       // of ugv_path[i - 1]
  double next_sample = 0.0;   // station of the next sample to emit
  for (std::size_t i = 1; i < ugv_path.size(); ++i) {
    const Eigen::Vector3d step = ugv_path[i] - ugv_path[i - 1];
    const double length = horizontal(step, out.up).norm();
    if (length < 1e-9) continue;  // a repeated point, or one straight above another
    direction = horizontal(step, out.up) / length;
    while (next_sample <= station + length) {
      const double t = (next_sample - station) / length;
      add(ugv_path[i - 1] + t * step, next_sample, direction);
      next_sample += spacing;
    }
    station += length;
  }
  // The last UGV point, unless the last sample already sits (nearly) on it.
  if (out.points.empty() || station - out.points.back().station_m > 0.25 * spacing) {
    add(ugv_path.back(), station, direction);
  }
}

std::size_t desired_from_centreline(const std::vector<Eigen::Vector3d>& centreline,
                                    const ReferenceParams& params, ReferencePaths& reference) {
  // The end segments are extended only when they run within this angle's cosine
  // of the tangent: a segment across the path would put P_h far to the side.
  constexpr double kMinExtensionCosine = 0.5;
  const Eigen::Vector3d& up = reference.up;
  const std::size_t n = centreline.size();
  std::size_t moved = 0;
  for (ReferencePoint& p : reference.points) {
    // Signed distance of each centreline point ahead of the cross-section plane.
    const auto ahead = [&](std::size_t k) { return (centreline[k] - p.floor).dot(p.tangent); };
    const auto point_on = [&](std::size_t k, double s0, double s1) -> Eigen::Vector3d {
      return centreline[k] + s0 / (s0 - s1) * (centreline[k + 1] - centreline[k]);
    };
    double best = INFINITY;
    Eigen::Vector3d found = Eigen::Vector3d::Zero();
    double s0 = ahead(0), first = s0;
    bool all_ahead = s0 > 0.0, all_behind = s0 < 0.0;
    for (std::size_t k = 0; k + 1 < n; ++k) {
      const double s1 = ahead(k + 1);
      all_ahead = all_ahead && s1 > 0.0;
      all_behind = all_behind && s1 < 0.0;
      if (((s0 <= 0.0 && s1 >= 0.0) || (s0 >= 0.0 && s1 <= 0.0)) && s0 != s1) {
        const Eigen::Vector3d q = point_on(k, s0, s1);
        const double side = horizontal(q - p.floor, up).norm();
        if (side < best) {
          best = side;
          found = q;
        }
      } else if (s0 == 0.0 && s1 == 0.0) {  // a segment lying in the plane: its nearer end
        for (const std::size_t e : {k, k + 1}) {
          const double side = horizontal(centreline[e] - p.floor, up).norm();
          if (side < best) {
            best = side;
            found = centreline[e];
          }
        }
      }
      s0 = s1;
    }
    if (!std::isfinite(best) && (all_ahead || all_behind)) {
      // Before the centreline's start or past its end: along its end segment.
      const std::size_t k = all_ahead ? 0 : n - 2;
      const double a0 = all_ahead ? first : ahead(n - 2), a1 = all_ahead ? ahead(1) : s0;
      const double run = horizontal(centreline[k + 1] - centreline[k], up).norm();
      if (run > 0.0 && std::abs(a1 - a0) >= kMinExtensionCosine * run) {
        found = point_on(k, a0, a1);
        best = 0.0;
      }
    }
    if (!std::isfinite(best)) continue;
    p.desired = found + params.desired_height_m * up;
    ++moved;
  }
  return moved;
}

}  // namespace flisp::uav
