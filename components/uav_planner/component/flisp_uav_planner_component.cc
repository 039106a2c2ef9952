// uav/flisp_planner: the FLISP UAV planner (components/uav_planner) as a
// component. Each UGV path is paired with the cloud of the same stamp (the UGV
// planner stamps its path with its cloud's stamp; stamp_tolerance_s only allows
// for stamps that went through float seconds on the way) and, when it comes,
// with the tunnel centreline of that stamp (P_h, paper IV-B; centreline_wait.h);
// each gives one UAV path and one status. A UGV path that is not valid, or empty,
// makes the UAV hold: an empty UAV path with the UGV's status (PATH_BLOCKED or
// PATH_INVALID) and the reason. With the UGV odometry on 'odometry', the lintel
// points of earlier frames are remembered (lintel_memory.h, our deviation from
// the per-scan planner: the OS1-64 loses a lintel 8-11 m before the gate) and
// planned on with each cloud's own; without it, each cloud is planned on alone.
// docs/components/uav_planner.md.
#include <chrono>
#include <exception>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "components/uav_planner/component/centreline_wait.h"
#include "components/uav_planner/component/lidar_in_odom.h"
#include "components/uav_planner/component/once_notes.h"
#include "components/uav_planner/component/gate_detections.h"
#include "components/uav_planner/component/uav_messages.h"
#include "components/uav_planner/config/uav_planner_config.h"
#include "components/uav_planner/lintel_memory.h"
#include "components/uav_planner/uav_planner.h"
#include "core/component.h"
#include "core/component_registry.h"
#include "flisp/msg/geometry.h"
#include "flisp/msg/path.h"
#include "flisp/msg/planner_status.h"
#include "flisp/msg/point_cloud.h"

namespace flisp::uav {

struct FlispUavPlannerParams {
  double stamp_tolerance_s = 1e-6;
  bool use_centreline = true;
  bool use_lintel_memory = true;
  LintelMemoryParams lintel_memory;
  double odometry_tolerance_s = 0.05;
  LidarMount mount;
  UavPlannerParams planner;

  void declare(core::ParameterDeclaration& d) {
    d.field("stamp_tolerance_s", stamp_tolerance_s,
            "largest |UGV path stamp - cloud (centreline) stamp| of a pair: the UGV planner "
            "copies its cloud's stamp, exact through DDS; 1 us allows for a stamp that went "
            "through float seconds, far below a LiDAR's frame period [s]")
        .range(0.0, 0.005);
    d.field("use_centreline", use_centreline,
            "read the UGV planner's tunnel centreline on input 'centreline' and project P_h "
            "from it (paper IV-B); false: no such input, P_h is the UGV path lifted");
    d.field("lintel_memory.enabled", use_lintel_memory,
            "remember the sluice-gate lintel points of earlier frames in the UGV odometry "
            "(input 'odometry') and dive under them once the LiDAR no longer sees them; false: "
            "no such input, each cloud planned on alone as in the paper");
    d.field("lintel_memory.voxel_m", lintel_memory.voxel_m,
            "remembered points are thinned to the lowest one per cube of this edge [m]");
    d.field("lintel_memory.forget_behind_m", lintel_memory.forget_behind_m,
            "a remembered point this far behind the LiDAR is forgotten (the gate is passed) [m]");
    d.field("lintel_memory.max_age_s", lintel_memory.max_age_s,
            "a remembered point last seen longer ago is forgotten (odometry drift) [s]");
    d.field("lintel_memory.max_points", lintel_memory.max_points,
            "remembered points at most; the oldest go first");
    d.field("odometry_tolerance_s", odometry_tolerance_s,
            "largest |cloud stamp - UGV odometry stamp| placing a cloud in odom for the lintel "
            "memory; beyond it the cloud is planned on alone [s]")
        .range(0.001, 1.0);
    d.field("mount.x_m", mount.x_m, "UGV LiDAR origin in the UGV's base_link [m]").range(-10.0, 10.0);
    d.field("mount.y_m", mount.y_m, "as x_m [m]").range(-10.0, 10.0);
    d.field("mount.z_m", mount.z_m, "as x_m [m]").range(-10.0, 10.0);
    d.field("mount.roll_rad", mount.roll_rad, "LiDAR frame in base_link, R = Rz Ry Rx [rad]")
        .range(-3.1416, 3.1416);
    d.field("mount.pitch_rad", mount.pitch_rad, "as roll_rad [rad]").range(-3.1416, 3.1416);
    d.field("mount.yaw_rad", mount.yaw_rad, "as roll_rad [rad]").range(-3.1416, 3.1416);
    declare_uav_planner_params(d, planner);
  }
  std::string validate() const {
    if (std::string bad = planner.validate(); !bad.empty()) return bad;
    return lintel_memory.validate();
  }
};

class FlispUavPlannerComponent : public core::Component {
 public:
  // UGV paths: reliable, queued (one a frame, none may be skipped). Clouds: best
  // effort (connects to any writer), the newest four kept to pair with.
  static constexpr core::QoS kUgvPathQoS{core::Reliability::kReliable,
                                         core::Durability::kVolatile, 4, core::WhenBusy::kQueue};
  static constexpr core::QoS kCloudQoS{core::Reliability::kBestEffort,
                                       core::Durability::kVolatile, 4,
                                       core::WhenBusy::kKeepLatest};
  // Centrelines: as the UGV paths they come with; the last four kept to be found.
  static constexpr core::QoS kCentrelineQoS{core::Reliability::kReliable,
                                            core::Durability::kVolatile, 4,
                                            core::WhenBusy::kQueue};
  static constexpr core::QoS kPathQoS{core::Reliability::kReliable, core::Durability::kVolatile,
                                      1, core::WhenBusy::kKeepLatest};
  static constexpr core::QoS kStatusQoS{core::Reliability::kReliable,
                                        core::Durability::kVolatile, 10,
                                        core::WhenBusy::kKeepLatest};
  // UGV odometry kept to place the clouds: 2.5 s at sim/ugv's 50 Hz, more than a
  // cloud's way through the UGV planner and the centreline wait.
  static constexpr std::size_t kOdometryHistory = 128;

  explicit FlispUavPlannerComponent(core::ComponentContext& context)
      : Component(context),
        params_(declare_parameters<FlispUavPlannerParams>()),
        planner_(params_.planner),
        lidar_in_odom_(params_.mount, core::seconds_to_ns(params_.odometry_tolerance_s),
                       kOdometryHistory),
        centrelines_(core::seconds_to_ns(params_.stamp_tolerance_s), kCentrelineQoS.depth,
                     [this](const Pair& pair, const MessagePtr& centreline, CentrelineMiss miss) {
                       plan_pair(*pair.first, *pair.second, centreline.get(), miss);
                     }) {
    path_out_ = declare_output<msg::Path>("path", kPathQoS);
    status_out_ = declare_output<msg::PlannerStatus>("status", kStatusQoS);
    detections_out_ = declare_output<msg::Detections>("detections", kStatusQoS);
    // The cloud history is kCloudQoS.depth clouds (3 MB each across processes).
    sync_ = declare_synchronized_inputs<msg::Path, msg::PointCloud>(
        "ugv_path", "cloud", params_.stamp_tolerance_s,
        [this](const MessagePtr& ugv_path, const core::MessagePtr<msg::PointCloud>& cloud) {
          on_pair(ugv_path, cloud);
        },
        kUgvPathQoS, kCloudQoS);
    if (params_.use_centreline) {
      declare_input<msg::Path>(
          "centreline", [this](const MessagePtr& centreline) { centrelines_.add_centreline(centreline); },
          kCentrelineQoS);
    }
    if (params_.use_lintel_memory) {
      memory_.emplace(params_.lintel_memory);
      declare_input<msg::Odometry>(
          "odometry", [this](const core::MessagePtr<msg::Odometry>& m) { lidar_in_odom_.add(m); },
          kSecondaryQoS);
    }
  }

  void start() override {
    log().info(core::cat("planning the UAV on UGV paths paired with the cloud of their stamp (within ",
                         params_.stamp_tolerance_s, " s)",
                         params_.use_centreline ? " and their tunnel centreline for P_h"
                                                : "; P_h from the UGV path (use_centreline: false)",
                         params_.use_lintel_memory
                             ? "; lintel points remembered in the UGV odometry (input 'odometry')"
                             : "; each cloud planned on alone (lintel_memory.enabled: false)"));
  }

 private:
  using SteadyClock = std::chrono::steady_clock;
  using MessagePtr = core::MessagePtr<msg::Path>;
  using Pair = std::pair<MessagePtr, core::MessagePtr<msg::PointCloud>>;

  void on_pair(const MessagePtr& ugv_path, const core::MessagePtr<msg::PointCloud>& cloud) {
    const bool plannable =
        ugv_path->status() == msg::PATH_VALID || ugv_path->status() == msg::PATH_PARTIAL;
    if (!plannable || !params_.use_centreline) {
      return plan_pair(*ugv_path, *cloud, nullptr, CentrelineMiss::none);
    }
    centrelines_.add_path(core::stamp_of(*ugv_path), Pair(ugv_path, cloud));
  }

  void plan_pair(const msg::Path& ugv_path, const msg::PointCloud& cloud,
                 const msg::Path* centreline, CentrelineMiss miss) {
    const auto started = SteadyClock::now();
    msg::Header header;
    header.stamp(ugv_path.header().stamp());
    header.frame_id(ugv_path.header().frame_id());

    if (ugv_path.status() != msg::PATH_VALID && ugv_path.status() != msg::PATH_PARTIAL) {
      const msg::PathStatus hold =
          ugv_path.status() == msg::PATH_BLOCKED ? msg::PATH_BLOCKED : msg::PATH_INVALID;
      return publish_holding(header, hold, msg::PLANNER_STOPPED,
                             core::cat("UAV holds: the UGV path is ",
                                       hold == msg::PATH_BLOCKED ? "blocked" : "invalid", ": ",
                                       ugv_path.reason()),
                             seconds_since(started), {});
    }
    if (cloud.header().frame_id() != ugv_path.header().frame_id()) {
      return publish_holding(header, msg::PATH_INVALID, msg::PLANNER_INVALID_INPUT,
                             core::cat("the cloud's frame '", cloud.header().frame_id(),
                                       "' is not the UGV path's frame '",
                                       ugv_path.header().frame_id(), "'"),
                             seconds_since(started), {});
    }
    ugv::CloudView view;
    if (const std::string bad = view_of(cloud, view); !bad.empty()) {
      return publish_holding(header, msg::PATH_INVALID, msg::PLANNER_INVALID_INPUT,
                             "cloud: " + bad, seconds_since(started), {});
    }
    const Eigen::Vector3d up = up_of(ugv_path);
    std::vector<Eigen::Vector3d> centreline_points;
    const std::string fallback = usable_centreline(ugv_path, centreline, miss, centreline_points);
    const core::TimeNs stamp = core::stamp_of(cloud);
    LidarInOdom::Placement placement;
    if (memory_) placement = lidar_in_odom_.at(stamp);
    const double time_s = core::ns_to_seconds(stamp);
    const std::vector<Eigen::Vector3f> nothing_remembered;
    UavPlan plan;
    try {
      plan = planner_.plan(positions_of(ugv_path), centreline_points, view, up,
                           placement.odom_from_lidar
                               ? memory_->recall(*placement.odom_from_lidar, time_s)
                               : nothing_remembered);
    } catch (const std::exception& error) {
      return publish_holding(header, msg::PATH_INVALID, msg::PLANNER_FAILED,
                             std::string("the planner threw: ") + error.what(),
                             seconds_since(started), {});
    }
    const msg::PlannerState state = planner_state_of(plan.status);
    std::string reason = plan.reason;
    // Where P_h came from, said when it changes; the non-finite count every cycle.
    const std::string source = !fallback.empty()           ? fallback
                               : plan.centreline_points > 0 ? std::string("centreline")
                                                            : "unusable: " + plan.centreline_problem;
    if (p_h_note_.worth_saying(source)) {
      if (!fallback.empty()) reason += "; P_h from the UGV path: " + fallback;
      log().info(fallback.empty() && plan.centreline_points > 0
                     ? std::string("P_h from the tunnel centreline")
                     : "P_h from the UGV path: " + (fallback.empty() ? plan.centreline_problem : fallback));
    }
    if (plan.non_finite_points > 0) {
      reason += core::cat("; ", plan.non_finite_points, " non-finite points skipped");
      // An organized scan has NaN where there is no return, in numbers that vary
      // from frame to frame: normal, said once.
      if (first_notes_.worth_saying("non-finite")) {
        log().info(core::cat("clouds with non-finite points (no return): ", plan.non_finite_points,
                             " skipped in this one (normal for an organized scan; counted in "
                             "each status, not said again)"));
      }
    }
    if (memory_) {
      if (placement.odom_from_lidar) {
        memory_->remember(plan.lintel_points_m, *placement.odom_from_lidar, time_s);
      } else {
        reason += "; lintel memory unused: " + placement.problem;
      }
      note_memory(placement);
    }
    path_out_.publish(make_uav_path(plan, header, up));
    status_out_.publish(make_uav_status(header, state, reason, seconds_since(started), plan.timings));
    detections_out_.publish(make_gate_detections(plan, header));
    note_state(state, plan.reason);
  }

  // The centreline's points in `points`, and "", or why P_h comes from the UGV
  // path this cycle (points left empty).
  static std::string usable_centreline(const msg::Path& ugv_path, const msg::Path* centreline,
                                       CentrelineMiss miss, std::vector<Eigen::Vector3d>& points) {
    switch (miss) {
      case CentrelineMiss::not_seen:
        return "no centreline has come with the UGV paths (input 'centreline' not connected?)";
      case CentrelineMiss::lost:
        return "the centreline of this UGV path did not come";
      case CentrelineMiss::none:
        break;
    }
    if (centreline == nullptr) return "use_centreline is false";
    if (centreline->header().frame_id() != ugv_path.header().frame_id()) {
      return core::cat("the centreline's frame '", centreline->header().frame_id(),
                       "' is not the UGV path's frame '", ugv_path.header().frame_id(), "'");
    }
    if (centreline->poses().empty()) return "the centreline is empty";
    points = positions_of(*centreline);
    return "";
  }

  void publish_holding(const msg::Header& header, msg::PathStatus path_status,
                       msg::PlannerState state, const std::string& reason, double total_s,
                       const ugv::StageTimings& timings) {
    path_out_.publish(make_holding_path(header, path_status, reason));
    status_out_.publish(make_uav_status(header, state, reason, total_s, timings));
    note_state(state, reason);
  }

  // Logs when the state changes (not every frame).
  void note_state(msg::PlannerState state, const std::string& reason) {
    if (state_ && *state_ == state) return;
    const std::string text = core::cat("UAV planner state ", static_cast<int>(state), ": ", reason);
    if (state == msg::PLANNER_OK) {
      log().info(text);
    } else if (state == msg::PLANNER_FAILED) {
      log().error(text);
    } else {
      log().warn(text);
    }
    state_ = state;
  }

  // The lintel memory's odometry, each kind said the first time it occurs: in use,
  // none yet (each cloud planned on alone until it comes), stale, unusable.
  void note_memory(const LidarInOdom::Placement& placement) {
    using Problem = LidarInOdom::Problem;
    if (!first_notes_.worth_saying(core::cat("lintel memory ", static_cast<int>(placement.kind)))) {
      return;
    }
    if (placement.kind == Problem::none) {
      log().info("lintel memory: clouds placed with the UGV odometry, lintel points remembered");
    } else if (placement.kind == Problem::no_odometry) {
      log().info("lintel memory unused: no UGV odometry on input 'odometry' yet; each cloud is "
                 "planned on alone until it comes");
    } else {
      log().warn("lintel memory unused for this cloud: " + placement.problem +
                 " (said once; the status of each such cycle says so)");
    }
  }

  static double seconds_since(SteadyClock::time_point start) {
    return std::chrono::duration<double>(SteadyClock::now() - start).count();
  }

  FlispUavPlannerParams params_;
  UavPlanner planner_;
  LidarInOdom lidar_in_odom_;
  std::optional<LintelMemory> memory_;  ///< with lintel_memory.enabled
  core::Output<msg::Path> path_out_;
  core::Output<msg::PlannerStatus> status_out_;
  core::Output<msg::Detections> detections_out_;
  CentrelineWait<Pair> centrelines_;
  std::shared_ptr<core::NearestStampSync<msg::Path, msg::PointCloud>> sync_;
  std::optional<msg::PlannerState> state_;
  ChangeNote p_h_note_;
  FirstNote first_notes_;
};

}  // namespace flisp::uav

FLISP_REGISTER_COMPONENT("uav/flisp_planner", flisp::uav::FlispUavPlannerComponent,
                         "FLISP UAV planner: UGV path + LiDAR cloud (+ tunnel centreline), same "
                         "stamp -> UAV path (dive under sluice gates, around obstacles) and "
                         "planner status")
