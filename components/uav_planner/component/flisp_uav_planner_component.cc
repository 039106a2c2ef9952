// uav/flisp_planner: the FLISP UAV planner (components/uav_planner) as a
// component. Each UGV path is paired with the cloud of the same stamp (the UGV
// planner stamps its path with its cloud's stamp; stamp_tolerance_s only allows
// for stamps that went through float seconds on the way) and, when it comes,
// with the tunnel centreline of that stamp (P_h, paper IV-B; centreline_wait.h);
// each gives one UAV path and one status. A UGV path that is not valid, or empty,
// makes the UAV hold: an empty UAV path with the UGV's status (PATH_BLOCKED or
// PATH_INVALID) and the reason. docs/components/uav_planner.md.
#include <chrono>
#include <exception>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "components/uav_planner/component/centreline_wait.h"
#include "components/uav_planner/component/once_notes.h"
#include "components/uav_planner/component/uav_messages.h"
#include "components/uav_planner/config/uav_planner_config.h"
#include "components/uav_planner/uav_planner.h"
#include "core/component.h"
#include "core/component_registry.h"
#include "flisp/msg/path.h"
#include "flisp/msg/planner_status.h"
#include "flisp/msg/point_cloud.h"

namespace flisp::uav {

struct FlispUavPlannerParams {
  double stamp_tolerance_s = 1e-6;
  bool use_centreline = true;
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
    declare_uav_planner_params(d, planner);
  }
  std::string validate() const { return planner.validate(); }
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

  explicit FlispUavPlannerComponent(core::ComponentContext& context)
      : Component(context),
        params_(declare_parameters<FlispUavPlannerParams>()),
        planner_(params_.planner),
        centrelines_(core::seconds_to_ns(params_.stamp_tolerance_s), kCentrelineQoS.depth,
                     [this](const Pair& pair, const MessagePtr& centreline, CentrelineMiss miss) {
                       plan_pair(*pair.first, *pair.second, centreline.get(), miss);
                     }) {
    path_out_ = declare_output<msg::Path>("path", kPathQoS);
    status_out_ = declare_output<msg::PlannerStatus>("status", kStatusQoS);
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
  }

  void start() override {
    log().info(core::cat("planning the UAV on UGV paths paired with the cloud of their stamp (within ",
                         params_.stamp_tolerance_s, " s)",
                         params_.use_centreline ? " and their tunnel centreline for P_h"
                                                : "; P_h from the UGV path (use_centreline: false)"));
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
    UavPlan plan;
    try {
      plan = planner_.plan(positions_of(ugv_path), centreline_points, view, up);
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
    }
    if (non_finite_note_.worth_saying(plan.non_finite_points)) {
      log().info(core::cat("clouds with non-finite points (no return): ", plan.non_finite_points,
                           " skipped in this one (counted in each status; said again when "
                           "the count halves, doubles or returns to zero)"));
    }
    path_out_.publish(make_uav_path(plan, header, up));
    status_out_.publish(make_uav_status(header, state, reason, seconds_since(started), plan.timings));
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

  static double seconds_since(SteadyClock::time_point start) {
    return std::chrono::duration<double>(SteadyClock::now() - start).count();
  }

  FlispUavPlannerParams params_;
  UavPlanner planner_;
  core::Output<msg::Path> path_out_;
  core::Output<msg::PlannerStatus> status_out_;
  CentrelineWait<Pair> centrelines_;
  std::shared_ptr<core::NearestStampSync<msg::Path, msg::PointCloud>> sync_;
  std::optional<msg::PlannerState> state_;
  ChangeNote p_h_note_;
  CountNote non_finite_note_;
};

}  // namespace flisp::uav

FLISP_REGISTER_COMPONENT("uav/flisp_planner", flisp::uav::FlispUavPlannerComponent,
                         "FLISP UAV planner: UGV path + LiDAR cloud (+ tunnel centreline), same "
                         "stamp -> UAV path (dive under sluice gates, around obstacles) and "
                         "planner status")
