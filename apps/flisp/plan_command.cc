// flisp plan --cloud FRAME.pcd --imu AX,AY,AZ [--params FILE.yaml]
//            [--uav-params FILE.yaml] [--json OUT.json]:
// one UGV planning cycle (components/ugv_planner) on a LiDAR frame read from a
// PCD file (components/pcd_io), the UAV planner (components/uav_planner) on its
// path and the same frame; both as JSON (plan_json.h).
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>

#include "apps/flisp/commands.h"
#include "apps/flisp/plan_json.h"
#include "components/pcd_io/pcd_frame.h"
#include "components/uav_planner/config/uav_planner_config.h"
#include "components/uav_planner/uav_planner.h"
#include "components/ugv_planner/config/ugv_planner_config.h"
#include "components/ugv_planner/ugv_planner.h"
#include "core/errors.h"

namespace flisp::apps {

namespace {

// Exit statuses of `flisp plan` beyond kExitOk (a path: ok or degraded),
// kExitFailure (the JSON file could not be written) and kExitUsage.
constexpr int kExitCloudFile = 3;     // the PCD file cannot be read or is not valid PCD
constexpr int kExitParamsFile = 4;    // a --params/--uav-params file cannot be read or is invalid
constexpr int kExitStopped = 5;       // status stopped: sound input, no tunnel to plan in
constexpr int kExitInvalidInput = 6;  // status invalid_input: cloud, IMU or parameters unusable

const char* kUsage =
    "usage: flisp plan --cloud FRAME.pcd --imu AX,AY,AZ [--params FILE.yaml]\n"
    "                  [--uav-params FILE.yaml] [--json OUT.json]\n"
    "Plans the UGV path (FLISP, paper section IV-A) on one LiDAR frame, the UAV path (section\n"
    "IV-B) on that path and frame, and prints both as JSON.\n"
    "\n"
    "options:\n"
    "  --cloud FRAME.pcd  the LiDAR frame, a PCD file (v0.5-0.7) as PCL writes it: DATA ascii,\n"
    "                     binary or binary_compressed; organized (HEIGHT > 1: rows are beams,\n"
    "                     columns azimuth steps, NaN where there is no return) or not (HEIGHT 1);\n"
    "                     fields x, y, z as F4 (float32) or F8 (float64, converted to float);\n"
    "                     other fields (intensity, ring, t, reflectivity, ...) are ignored.\n"
    "                     Points in metres in the LiDAR frame: x forward, y left, z up. VIEWPOINT\n"
    "                     is not applied. The file is checked before PCL reads it: a truncated or\n"
    "                     inconsistent file is an error naming the line or byte.\n"
    "  --imu AX,AY,AZ     the accelerometer's specific force in m/s^2 in the LiDAR frame, three\n"
    "                     finite numbers: about 0,0,9.81 when level and still (gravity's\n"
    "                     reaction points up). Roll and pitch come from it.\n"
    "  --params FILE.yaml planner parameters, one YAML mapping per stage (input, attitude,\n"
    "                     binning, fit, outliers, floor_projection, obstacles; docs/ugv_planner.md);\n"
    "                     fields left out keep their defaults. Default: all defaults.\n"
    "  --uav-params FILE.yaml  UAV planner parameters, one YAML mapping per group (reference,\n"
    "                     safety, optimizer, gate; docs/uav_planner.md). Default: all defaults.\n"
    "  --json OUT.json    write the JSON to OUT.json and a one-line summary to stdout\n"
    "                     (default: the JSON to stdout)\n"
    "\n"
    "JSON: one object:\n"
    "  status             \"ok\", \"degraded\" (a stage fell back; reason says which),\n"
    "                     \"stopped\" (no tunnel to plan in) or \"invalid_input\"\n"
    "  reason             one line: a summary, or what went wrong with values\n"
    "  ugv_path           [[x, y, z], ...] metres, LiDAR frame, on the floor, near to far\n"
    "                     (empty unless ok or degraded)\n"
    "  uav_path           [[x, y, z], ...] metres, LiDAR frame: the UAV's waypoints over the UGV\n"
    "                     path, one per metre (empty unless uav.status is ok or shortened,\n"
    "                     the safe part before an obstacle it cannot pass: else the UAV holds)\n"
    "  timing_ms          milliseconds per planner stage (input, attitude, binning, ...) and total\n"
    "  path_points, path_length_m   size and polyline length of ugv_path\n"
    "  attitude           roll_rad, pitch_rad, yaw_rad (the LiDAR's heading relative to the\n"
    "                     tunnel, + left) and aligned_from_lidar_wxyz (quaternion q_d, eq. 2)\n"
    "  tunnel_diameter_m, tunnel_diameter_estimated, step_m (eq. 3), shape (straight|curved),\n"
    "  outliers_corrected, floor (stage 6 status), obstacle_points (stage 7)\n"
    "  avoided            stage 8: [{obstacle_start_m, obstacle_end_m, offset_m, clearance_m,\n"
    "                     firefly_iterations}, ...], one per obstacle cluster passed\n"
    "  pose_correction_applied, pose_transition_points (eq. 21-24), points_pruned,\n"
    "  view_reach_m       how far ahead the scan shows boundaries or floor (stage 10's input)\n"
    "  uav                the UAV planner: status (ok|blocked|invalid_input), reason, timing_ms,\n"
    "                     path_points, path_length_m, corridor_points, non_finite_points,\n"
    "                     neighbour_points, projected_points (eq. 25), gate {lintel_points,\n"
    "                     dived_waypoints, lowest_lintel_height_m, lowest_waypoint_height_m,\n"
    "                     first_station_m, last_station_m}, optimizer {sweeps, moves,\n"
    "                     evaluations, min_clearance_m}\n"
    "  input              cloud, encoding, rows, cols, organized, points, finite_points,\n"
    "                     xyz_type, fields, viewpoint, load_ms, specific_force_mps2, params,\n"
    "                     uav_params\n"
    "  Numbers that are not finite are null.\n"
    "\n"
    "exit status: (the UGV plan's; the UAV's verdict is uav.status)\n"
    "  0  a path was planned (status ok or degraded)\n"
    "  1  the --json file could not be written, or an internal error\n"
    "  2  usage: unknown or repeated option, missing --cloud or --imu, malformed --imu\n"
    "  3  the PCD file does not exist, is a directory, cannot be read or is not valid PCD\n"
    "  4  the --params or --uav-params file cannot be read or holds an unknown or invalid\n"
    "     parameter\n"
    "  5  status stopped (the JSON is still written)\n"
    "  6  status invalid_input, e.g. a PCD file of 0 points, a zero or absurd --imu vector\n"
    "     (the JSON is still written)\n";

struct PlanOptions {
  std::string cloud;
  std::string imu;
  std::string params;
  std::string uav_params;
  std::string json;
};

int usage_error(const std::string& message) {
  std::cerr << "flisp plan: " << message
            << "\nusage: flisp plan --cloud FRAME.pcd --imu AX,AY,AZ [--params FILE.yaml] "
               "[--uav-params FILE.yaml] [--json OUT.json]\n('flisp plan --help' describes "
               "everything)\n";
  return kExitUsage;
}

// "" when the arguments are usable, else what is wrong with them.
std::string parse_options(const Args& args, PlanOptions& options) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    std::string* target = arg == "--cloud"    ? &options.cloud
                          : arg == "--imu"    ? &options.imu
                          : arg == "--params" ? &options.params
                          : arg == "--uav-params" ? &options.uav_params
                          : arg == "--json"   ? &options.json
                                              : nullptr;
    if (target == nullptr) return "unknown argument '" + arg + "'";
    if (i + 1 >= args.size()) return arg + " needs a value";
    if (!target->empty()) return arg + " given twice";
    *target = args[++i];
    if (target->empty()) return arg + " needs a non-empty value";
  }
  if (options.cloud.empty()) return "--cloud FRAME.pcd is required";
  if (options.imu.empty()) return "--imu AX,AY,AZ is required";
  return "";
}

// AX,AY,AZ: three finite numbers separated by commas (spaces around them allowed).
std::string parse_imu(const std::string& text, Eigen::Vector3d& force) {
  const char* names[3] = {"AX", "AY", "AZ"};
  std::size_t start = 0;
  for (int axis = 0; axis < 3; ++axis) {
    const std::size_t comma = text.find(',', start);
    if ((axis < 2) != (comma != std::string::npos)) {
      return "--imu '" + text + "' must be three numbers AX,AY,AZ in m/s^2 (e.g. 0,0,9.81)";
    }
    const std::string part =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const std::size_t first = part.find_first_not_of(' ');
    const std::size_t last = part.find_last_not_of(' ');
    const std::string number = first == std::string::npos ? "" : part.substr(first, last - first + 1);
    char* end = nullptr;
    const double value = std::strtod(number.c_str(), &end);
    if (number.empty() || end != number.c_str() + number.size()) {
      return std::string("--imu '") + text + "': " + names[axis] + " '" + number +
             "' is not a number";
    }
    if (!std::isfinite(value)) {
      return std::string("--imu '") + text + "': " + names[axis] + " '" + number +
             "' is not finite";
    }
    force[axis] = value;
    start = comma + 1;
  }
  return "";
}

int exit_status(ugv::PlanStatus status) {
  switch (status) {
    case ugv::PlanStatus::ok:
    case ugv::PlanStatus::degraded: return kExitOk;
    case ugv::PlanStatus::stopped: return kExitStopped;
    case ugv::PlanStatus::invalid_input: return kExitInvalidInput;
  }
  return kExitFailure;
}

bool is_identity_viewpoint(const pcd::PcdHeader& header) {
  const auto& v = header.viewpoint;
  return v[0] == 0.0 && v[1] == 0.0 && v[2] == 0.0 && v[3] == 1.0 && v[4] == 0.0 && v[5] == 0.0 &&
         v[6] == 0.0;
}

}  // namespace

int plan_command(const Args& args) {
  if (args.empty()) {
    std::cerr << kUsage;
    return kExitUsage;
  }
  for (const std::string& arg : args) {
    if (arg == "--help" || arg == "-h") {
      std::cout << kUsage;
      return kExitOk;
    }
  }
  PlanOptions options;
  if (const std::string problem = parse_options(args, options); !problem.empty()) {
    return usage_error(problem);
  }
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  if (const std::string problem = parse_imu(options.imu, force); !problem.empty()) {
    return usage_error(problem);
  }

  ugv::UgvPlannerParams params;
  if (!options.params.empty()) {
    try {
      params = ugv::load_ugv_planner_params(options.params);
    } catch (const core::ConfigError& error) {
      std::cerr << "flisp plan: " << error.what() << "\n";
      return kExitParamsFile;
    }
  }

  uav::UavPlannerParams uav_params;
  if (!options.uav_params.empty()) {
    try {
      uav_params = uav::load_uav_planner_params(options.uav_params);
    } catch (const core::ConfigError& error) {
      std::cerr << "flisp plan: " << error.what() << "\n";
      return kExitParamsFile;
    }
  }

  const auto load_start = std::chrono::steady_clock::now();
  pcd::PcdFrame frame;
  try {
    frame = pcd::load_pcd_file(options.cloud);
  } catch (const pcd::PcdError& error) {
    std::cerr << "flisp plan: " << error.what() << "\n";
    return kExitCloudFile;
  }
  const std::chrono::duration<double, std::milli> load_time =
      std::chrono::steady_clock::now() - load_start;
  if (!is_identity_viewpoint(frame.header)) {
    std::cerr << "flisp plan: note: " << options.cloud
              << " has a VIEWPOINT other than the identity; the points are used as stored (in "
                 "the LiDAR frame)\n";
  }

  const ugv::UgvPlan plan = ugv::plan(frame.view(), force, params);
  // The UAV over the UGV path in the same frame; up is against gravity, i.e. along
  // the specific force (a zero force is refused by the UGV planner: no path, the UAV holds).
  const Eigen::Vector3d up = force.norm() > 0.0 ? Eigen::Vector3d(force.normalized())
                                                : Eigen::Vector3d::UnitZ();
  const uav::UavPlan uav_plan =
      uav::plan(plan.path_m, plan.centreline_m, frame.view(), up, uav_params);
  const std::string json = plan_json(plan, uav_plan,
                                     PlanInput{options.cloud, &frame, load_time.count(), force,
                                               options.params, options.uav_params});
  if (options.json.empty()) {
    std::cout << json << std::flush;
  } else {
    std::ofstream out(options.json, std::ios::binary | std::ios::trunc);
    out << json;
    out.close();
    if (!out) {
      std::cerr << "flisp plan: cannot write '" << options.json << "' (" << std::strerror(errno)
                << ")\n";
      return kExitFailure;
    }
    std::cout << ugv::to_string(plan.status) << ": " << plan.path_m.size() << " path points over "
              << path_length_m(plan.path_m) << " m, planned in "
              << ugv::stage_duration_ms(plan.timings, "total") << " ms; UAV "
              << uav::to_string(uav_plan.status) << ": " << uav_plan.path_m.size()
              << " waypoints in " << ugv::stage_duration_ms(uav_plan.timings, "total")
              << " ms; JSON written to " << options.json << "\n";
  }
  const int status = exit_status(plan.status);
  if (status != kExitOk) {
    std::cerr << "flisp plan: " << ugv::to_string(plan.status) << ": " << plan.reason << "\n";
  }
  return status;
}

}  // namespace flisp::apps
