// The FLISP UAV planner (paper section IV-B) as one call: the UGV planner's final
// path and the LiDAR cloud in, the UAV's waypoints out.
//
// Stages (docs/uav_planner.md): reference paths P_lowest and P_h (from the tunnel
// centreline when given), the initial path
// of eq. (25), the corridor points (the cloud's, and the lintel points of earlier
// frames when a LintelMemory recalls them: lintel_memory.h, our deviation), the
// sluice-gate dive and recovery, the per-segment obstacle search, the
// dynamic-sampling optimisation of eq. (26)-(35) and a final check of every
// constraint, which keeps the path's safe prefix when only its far part breaks
// one (path_check.h, our deviation).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "components/uav_planner/corridor_points.h"
#include "components/uav_planner/gate_dive.h"
#include "components/uav_planner/path_grid.h"
#include "components/uav_planner/reference_paths.h"
#include "components/uav_planner/sampling_optimizer.h"
#include "components/uav_planner/segment_neighbours.h"
#include "components/uav_planner/uav_planner_params.h"
#include "components/ugv_planner/cloud_view.h"
#include "components/ugv_planner/stage_timer.h"

namespace flisp::uav {

enum class UavPlanStatus {
  ok,            ///< a path that keeps every constraint
  /// The path's safe prefix: its far part breaks a constraint (e.g. a gate too
  /// low to dive under), so it ends before the first waypoint that does (our
  /// deviation, safety.min_prefix_m); the reason says where and why.
  shortened,
  blocked,       ///< sound input, no safe path (no UGV path, a gate too low, no clearance)
  invalid_input  ///< the UGV path, the up direction, the cloud or the parameters are unusable
};
const char* to_string(UavPlanStatus status);

struct UavPlan {
  UavPlanStatus status = UavPlanStatus::invalid_input;
  /// A one-line summary for ok; for shortened where the path ends and why, then
  /// the summary ("path ends 28 m ahead: waypoint 29 passes 0.17 m from a point
  /// (r_safe 0.8 m); 29 waypoints, ..."); else what went wrong with values.
  std::string reason;
  /// UAV waypoints in the LiDAR frame, one per reference sample, near to far
  /// (shortened: the safe prefix). Empty unless ok or shortened (the UAV holds).
  std::vector<Eigen::Vector3d> path_m;
  /// Shortened: the station of the last waypoint kept, along the UGV path from
  /// its first point [m]; 0 otherwise.
  double truncated_at_m = 0.0;

  std::size_t corridor_points = 0;   ///< cloud points in the corridor band (corridor_points.h)
  /// Cloud points read and skipped for a NaN/inf coordinate (rows of an organized
  /// scan that cannot reach the corridor are not read: corridor_rows_skipped).
  std::size_t non_finite_points = 0;
  std::size_t corridor_rows_skipped = 0;  ///< organized rows whose beam cannot reach the band
  std::size_t neighbour_points = 0;  ///< points kept for the segments (eq. (28) search)
  std::size_t projected_points = 0;  ///< eq. (25): P_h points moved onto the sphere
  /// P_h points taken from the tunnel centreline (paper IV-B); 0 when none was
  /// given or it was unusable, and P_h is the UGV path lifted (see
  /// centreline_problem).
  std::size_t centreline_points = 0;
  /// Why a centreline that was given was not used, e.g. "centreline point 3 is
  /// not finite"; "" when it was used or none was given.
  std::string centreline_problem;
  /// Remembered lintel points given to the planner (lintel_memory.h) that lie in
  /// the corridor: they join the obstacle set E with the cloud's own.
  std::size_t remembered_points = 0;
  GateDive gate;
  /// The lintel points the gate stage found in this cloud (LiDAR frame), for a
  /// LintelMemory to keep; the remembered ones it used are not among them.
  std::vector<Eigen::Vector3f> lintel_points_m;
  OptimizerReport optimizer;
  /// "input", "reference", "corridor", "gate", "neighbours", "optimise", "check",
  /// "total", in milliseconds.
  ugv::StageTimings timings;
};

/// Buffers one cycle reuses from the one before.
struct UavWorkspace {
  ReferencePaths reference;
  PathGrid grid;
  std::vector<CorridorPoint> corridor;
  std::vector<CorridorPoint> remembered;  ///< the remembered lintel points in the corridor
  SegmentNeighbours neighbours;
  OptimizerWorkspace optimizer;
};

/// Plans the UAV path over `ugv_path` (the UGV planner's final path, LiDAR frame,
/// on the floor, near to far) in `cloud` (the same frame). `centreline`: the
/// tunnel centreline on the floor as the UGV planner found it before obstacle
/// avoidance (same frame, near to far), from which P_h is projected (paper IV-B);
/// empty, or unusable (UavPlan::centreline_problem), and P_h is the UGV path
/// lifted. `up`: the direction against gravity in that frame (+z when the LiDAR
/// is level). Never throws on bad data or parameters.
UavPlan plan(const std::vector<Eigen::Vector3d>& ugv_path,
             const std::vector<Eigen::Vector3d>& centreline, const ugv::CloudView& cloud,
             const Eigen::Vector3d& up, const UavPlannerParams& params);
/// plan() without a centreline: P_h is the UGV path lifted.
UavPlan plan(const std::vector<Eigen::Vector3d>& ugv_path, const ugv::CloudView& cloud,
             const Eigen::Vector3d& up, const UavPlannerParams& params);

/// plan() with the caller's workspace (no allocation once it has grown) and
/// `remembered_lintel`: lintel points of earlier frames in this frame's LiDAR
/// frame (LintelMemory::recall(), lintel_memory.h; empty: the paper's per-scan
/// planner). Those in the corridor are planned on as the cloud's own points: the
/// gate stage dives under them, the optimiser and the final check keep r_safe
/// from them.
UavPlan plan_with(const std::vector<Eigen::Vector3d>& ugv_path,
                  const std::vector<Eigen::Vector3d>& centreline, const ugv::CloudView& cloud,
                  const Eigen::Vector3d& up, const std::vector<Eigen::Vector3f>& remembered_lintel,
                  const UavPlannerParams& params, UavWorkspace& workspace);

/// One planner per stream of frames: validated parameters and a workspace.
class UavPlanner {
 public:
  /// Throws std::invalid_argument with UavPlannerParams::validate()'s message.
  explicit UavPlanner(const UavPlannerParams& params);
  UavPlan plan(const std::vector<Eigen::Vector3d>& ugv_path,
               const std::vector<Eigen::Vector3d>& centreline, const ugv::CloudView& cloud,
               const Eigen::Vector3d& up);
  UavPlan plan(const std::vector<Eigen::Vector3d>& ugv_path, const ugv::CloudView& cloud,
               const Eigen::Vector3d& up);
  /// With the lintel points a LintelMemory recalled into this frame (plan_with()).
  UavPlan plan(const std::vector<Eigen::Vector3d>& ugv_path,
               const std::vector<Eigen::Vector3d>& centreline, const ugv::CloudView& cloud,
               const Eigen::Vector3d& up, const std::vector<Eigen::Vector3f>& remembered_lintel);
  const UavPlannerParams& params() const { return params_; }

 private:
  UavPlannerParams params_;
  UavWorkspace workspace_;
};

}  // namespace flisp::uav
