#include "apps/flisp/plan_json.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>

#include "core/introspection/value.h"
#include "core/introspection/value_render.h"

namespace flisp::apps {

namespace {

namespace fi = flisp::introspection;

// Numbers and strings as flisp_introspection renders them (shortest round-trip
// text, JSON escapes), but null for NaN and infinities.
std::string number(double value) {
  return std::isfinite(value) ? fi::to_json(fi::Value::from_double(value)) : "null";
}
std::string number(std::uint64_t value) { return std::to_string(value); }
std::string text(const std::string& value) { return fi::to_json(fi::Value::from_string(value)); }
std::string boolean(bool value) { return value ? "true" : "false"; }

std::string vector3(double x, double y, double z) {
  return "[" + number(x) + ", " + number(y) + ", " + number(z) + "]";
}

// One "key": value line of an object at `indent`, with the comma unless last.
class ObjectLines {
 public:
  explicit ObjectLines(std::string indent) : indent_(std::move(indent)) {}
  ObjectLines& add(const std::string& key, const std::string& json) {
    if (!out_.empty()) out_ += ",\n";
    out_ += indent_ + text(key) + ": " + json;
    return *this;
  }
  std::string close(const std::string& outer_indent) const {
    return "{\n" + out_ + "\n" + outer_indent + "}";
  }

 private:
  std::string indent_;
  std::string out_;
};

std::string path_json(const std::vector<Eigen::Vector3d>& path) {
  if (path.empty()) return "[]";
  std::string out = "[\n";
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Eigen::Vector3d& p = path[i];
    out += "    " + vector3(p.x(), p.y(), p.z()) + (i + 1 < path.size() ? ",\n" : "\n");
  }
  return out + "  ]";
}

std::string timing_json(const ugv::StageTimings& timings) {
  std::string out = "{";
  for (std::size_t i = 0; i < timings.size(); ++i) {
    out += (i ? ", " : "") + text(timings[i].stage) + ": " + number(timings[i].duration_ms);
  }
  return out + "}";
}

// The UAV planner's verdict and what its stages found (its path is "uav_path").
std::string uav_json(const uav::UavPlan& plan) {
  const uav::GateDive& g = plan.gate;
  ObjectLines lines("    ");
  lines.add("status", text(uav::to_string(plan.status)))
      .add("reason", text(plan.reason))
      .add("timing_ms", timing_json(plan.timings))
      .add("path_points", number(std::uint64_t{plan.path_m.size()}))
      .add("path_length_m", number(path_length_m(plan.path_m)))
      .add("corridor_points", number(std::uint64_t{plan.corridor_points}))
      .add("non_finite_points", number(std::uint64_t{plan.non_finite_points}))
      .add("neighbour_points", number(std::uint64_t{plan.neighbour_points}))
      .add("projected_points", number(std::uint64_t{plan.projected_points}))
      .add("gate", "{\"lintel_points\": " + number(std::uint64_t{g.lintel_points}) +
                       ", \"dived_waypoints\": " + number(std::uint64_t{g.dived_waypoints}) +
                       ", \"lowest_lintel_height_m\": " + number(g.lowest_lintel_height_m) +
                       ", \"lowest_waypoint_height_m\": " + number(g.lowest_waypoint_height_m) +
                       ", \"first_station_m\": " + number(g.first_station_m) +
                       ", \"last_station_m\": " + number(g.last_station_m) + "}")
      .add("optimizer", "{\"sweeps\": " + number(std::uint64_t{plan.optimizer.sweeps}) +
                            ", \"moves\": " + number(std::uint64_t{plan.optimizer.moves}) +
                            ", \"evaluations\": " + number(std::uint64_t{plan.optimizer.evaluations}) +
                            ", \"min_clearance_m\": " + number(plan.optimizer.min_clearance_m) + "}");
  return lines.close("  ");
}

std::string attitude_json(const ugv::UgvPlan& plan) {
  const Eigen::Quaterniond& q = plan.aligned_from_lidar;
  return "{\"roll_rad\": " + number(plan.roll_rad) + ", \"pitch_rad\": " + number(plan.pitch_rad) +
         ", \"yaw_rad\": " + number(plan.yaw_rad) + ", \"aligned_from_lidar_wxyz\": [" +
         number(q.w()) + ", " + number(q.x()) + ", " + number(q.y()) + ", " + number(q.z()) +
         "]}";
}

// Stage 8: each obstacle cluster passed, with its along-path extent, the lateral
// offset the path takes there and the clearance it keeps.
std::string avoided_json(const ugv::UgvPlan& plan) {
  std::string out = "[";
  for (std::size_t i = 0; i < plan.avoided.size(); ++i) {
    const ugv::AvoidedCluster& c = plan.avoided[i];
    out += std::string(i ? ", " : "") + "{\"obstacle_start_m\": " + number(c.obstacle_start_m) +
           ", \"obstacle_end_m\": " + number(c.obstacle_end_m) +
           ", \"offset_m\": " + number(c.offset_m) + ", \"clearance_m\": " + number(c.clearance_m) +
           ", \"firefly_iterations\": " + number(std::uint64_t{c.iterations}) + "}";
  }
  return out + "]";
}

std::string input_json(const PlanInput& input) {
  ObjectLines lines("    ");
  lines.add("cloud", text(input.cloud_file));
  if (input.frame != nullptr) {
    const pcd::PcdFrame& frame = *input.frame;
    std::string fields = "[";
    for (std::size_t i = 0; i < frame.header.fields.size(); ++i) {
      fields += (i ? ", " : "") + text(frame.header.fields[i].name);
    }
    const auto& v = frame.header.viewpoint;
    lines.add("encoding", text(pcd::to_string(frame.header.encoding)))
        .add("rows", number(std::uint64_t{frame.rows}))
        .add("cols", number(std::uint64_t{frame.cols}))
        .add("organized", boolean(frame.organized))
        .add("points", number(std::uint64_t{frame.size()}))
        .add("finite_points", number(std::uint64_t{frame.finite_points()}))
        .add("xyz_type", text(frame.xyz_was_double() ? "float64" : "float32"))
        .add("fields", fields + "]")
        .add("viewpoint", "[" + number(v[0]) + ", " + number(v[1]) + ", " + number(v[2]) + ", " +
                              number(v[3]) + ", " + number(v[4]) + ", " + number(v[5]) + ", " +
                              number(v[6]) + "]")
        .add("load_ms", number(input.load_ms));
  }
  const Eigen::Vector3d& f = input.specific_force_mps2;
  lines.add("specific_force_mps2", vector3(f.x(), f.y(), f.z()))
      .add("params", input.params_file.empty() ? "null" : text(input.params_file))
      .add("uav_params", input.uav_params_file.empty() ? "null" : text(input.uav_params_file));
  return lines.close("  ");
}

}  // namespace

double path_length_m(const std::vector<Eigen::Vector3d>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

std::string plan_json(const ugv::UgvPlan& plan, const uav::UavPlan& uav_plan,
                      const PlanInput& input) {
  ObjectLines lines("  ");
  lines.add("status", text(ugv::to_string(plan.status)))
      .add("reason", text(plan.reason))
      .add("ugv_path", path_json(plan.path_m))
      .add("uav_path", path_json(uav_plan.path_m))
      .add("timing_ms", timing_json(plan.timings))
      .add("path_points", number(std::uint64_t{plan.path_m.size()}))
      .add("path_length_m", number(path_length_m(plan.path_m)))
      .add("attitude", attitude_json(plan))
      .add("tunnel_diameter_m", number(plan.tunnel_diameter_m))
      .add("tunnel_diameter_estimated", boolean(plan.tunnel_diameter_estimated))
      .add("step_m", number(plan.step_m))
      .add("shape", text(ugv::to_string(plan.shape)))
      .add("outliers_corrected", number(std::uint64_t{plan.outliers_corrected}))
      .add("floor", text(ugv::to_string(plan.floor)))
      .add("obstacle_points", number(std::uint64_t{plan.obstacle_points}))
      .add("avoided", avoided_json(plan))
      .add("pose_correction_applied", boolean(plan.pose_correction_applied))
      .add("pose_transition_points", number(std::uint64_t{plan.pose_transition_points}))
      .add("points_pruned", number(std::uint64_t{plan.points_pruned}))
      .add("view_reach_m", number(plan.view_reach_m))
      .add("uav", uav_json(uav_plan))
      .add("input", input_json(input));
  return lines.close("") + "\n";
}

}  // namespace flisp::apps
