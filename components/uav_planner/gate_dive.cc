#include "components/uav_planner/gate_dive.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace flisp::uav {

namespace {

struct LintelPoint {
  double station_m;
  double height_m;  // above the floor there
};

// Where `q` lies along the reference path, seen from above: station, height
// above the floor there and horizontal distance from the path.
struct PathPosition {
  double station_m = 0.0;
  double height_m = 0.0;
  double horizontal_m = std::numeric_limits<double>::infinity();
  double waypoint_height_m = 0.0;  // the UAV path's height above the floor there
};

// Among the segments next to `near` (the path grid's nearest at the point's cell).
PathPosition locate(const ReferencePaths& reference, const std::vector<Eigen::Vector3d>& waypoints,
                    const Eigen::Vector3d& q, std::size_t near) {
  const Eigen::Vector3d& up = reference.up;
  PathPosition best;
  const std::size_t first = near > 0 ? near - 1 : 0;
  const std::size_t last = std::min(near + 2, reference.points.size() - 1);
  for (std::size_t j = first; j < last; ++j) {
    const ReferencePoint& p0 = reference.points[j];
    const ReferencePoint& p1 = reference.points[j + 1];
    Eigen::Vector3d d = p1.floor - p0.floor;
    d -= d.dot(up) * up;
    const double length_sq = d.squaredNorm();
    Eigen::Vector3d rel = q - p0.floor;
    rel -= rel.dot(up) * up;
    const double t = length_sq > 0.0 ? std::clamp(rel.dot(d) / length_sq, 0.0, 1.0) : 0.0;
    const double horizontal = (rel - t * d).norm();
    if (horizontal >= best.horizontal_m) continue;
    const Eigen::Vector3d floor = p0.floor + t * (p1.floor - p0.floor);
    const Eigen::Vector3d waypoint = waypoints[j] + t * (waypoints[j + 1] - waypoints[j]);
    best.horizontal_m = horizontal;
    best.station_m = p0.station_m + t * (p1.station_m - p0.station_m);
    best.height_m = (q - floor).dot(up);
    best.waypoint_height_m = (waypoint - floor).dot(up);
  }
  return best;
}

}  // namespace

void plan_gate_dive(const ReferencePaths& reference,
                    const std::vector<CorridorPoint>& corridor_points, std::size_t first_remembered,
                    const SafetyParams& safety, const GateParams& gate,
                    std::vector<Eigen::Vector3d>& waypoints, GateDive& out,
                    std::vector<Eigen::Vector3f>& cloud_lintel) {
  out = GateDive{};
  cloud_lintel.clear();
  const Eigen::Vector3d& up = reference.up;
  const std::vector<ReferencePoint>& ref = reference.points;
  double lowest_floor_u = std::numeric_limits<double>::infinity();
  for (const ReferencePoint& p : ref) lowest_floor_u = std::min(lowest_floor_u, p.floor.dot(up));

  // 1. Lintel points: within the corridor seen from above, high enough to pass
  //    under, and closer above the path than r_safe (plus the margin). Points
  //    close beside the path (r_safe) lower down, where the UAV would fly under a
  //    lintel, are kept too: with them there is no opening, but a pillar.
  std::vector<LintelPoint> lintel, below;
  const double clearance = safety.r_safe_m + gate.dive_margin_m;
  const double lowest_relevant = safety.min_flight_height_m - safety.r_safe_m;
  for (std::size_t k = 0; k < corridor_points.size(); ++k) {
    const CorridorPoint& c = corridor_points[k];
    const Eigen::Vector3d q = c.point.cast<double>();
    if (q.dot(up) - lowest_floor_u < lowest_relevant) continue;  // cheap pre-test
    const PathPosition at = locate(reference, waypoints, q, static_cast<std::size_t>(c.segment));
    if (at.horizontal_m <= safety.corridor_radius_m && at.height_m >= gate.lintel_min_height_m &&
        at.height_m < at.waypoint_height_m + clearance) {
      lintel.push_back({at.station_m, at.height_m});
      if (k < first_remembered) {
        cloud_lintel.push_back(c.point);
      } else {
        ++out.remembered_lintel_points;
      }
    } else if (at.horizontal_m <= safety.r_safe_m && at.height_m >= lowest_relevant) {
      below.push_back({at.station_m, at.height_m});
    }
  }
  out.lintel_points = lintel.size();
  if (lintel.empty()) return;
  out.lowest_lintel_height_m = std::numeric_limits<double>::infinity();
  for (const LintelPoint& l : lintel) {
    out.lowest_lintel_height_m = std::min(out.lowest_lintel_height_m, l.height_m);
  }

  // 2. Under the lintel: each waypoint within hold_m (and half a spacing) of a
  //    lintel point goes to the lowest lintel height there less the clearance,
  //    unless something stands under that lintel near the path (a pillar, left to
  //    the lateral optimiser).
  std::vector<double> height(ref.size());
  for (std::size_t i = 0; i < ref.size(); ++i) height[i] = (waypoints[i] - ref[i].floor).dot(up);
  const std::vector<double> original = height;
  const double reach = gate.hold_m + 0.5 * (ref.size() > 1 ? ref[1].station_m - ref[0].station_m : 0.0);
  for (std::size_t i = 0; i < ref.size(); ++i) {
    double ceiling = std::numeric_limits<double>::infinity();
    for (const LintelPoint& l : lintel) {
      if (std::abs(l.station_m - ref[i].station_m) <= reach) ceiling = std::min(ceiling, l.height_m);
    }
    if (!std::isfinite(ceiling) || ceiling - clearance >= height[i]) continue;
    const bool opening = std::none_of(below.begin(), below.end(), [&](const LintelPoint& b) {
      return std::abs(b.station_m - ref[i].station_m) <= reach && b.height_m < ceiling;
    });
    if (opening) height[i] = ceiling - clearance;
  }

  // 3. Descent and recovery: no climb or descent steeper than max_climb_slope,
  //    in both directions along the path (lowering only).
  for (std::size_t i = 1; i < ref.size(); ++i) {
    const double run = ref[i].station_m - ref[i - 1].station_m;
    height[i] = std::min(height[i], height[i - 1] + gate.max_climb_slope * run);
  }
  for (std::size_t i = ref.size() - 1; i-- > 0;) {
    const double run = ref[i + 1].station_m - ref[i].station_m;
    height[i] = std::min(height[i], height[i + 1] + gate.max_climb_slope * run);
  }

  out.lowest_waypoint_height_m = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < ref.size(); ++i) {
    out.lowest_waypoint_height_m = std::min(out.lowest_waypoint_height_m, height[i]);
    if (height[i] >= original[i] - 1e-9) continue;
    if (out.dived_waypoints == 0) out.first_station_m = ref[i].station_m;
    out.last_station_m = ref[i].station_m;
    ++out.dived_waypoints;
    waypoints[i] += (height[i] - original[i]) * up;
  }
}

}  // namespace flisp::uav
