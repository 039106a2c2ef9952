// uav/flisp_planner: the FLISP UAV planner (components/uav_planner) as a
// component. Each UGV path is paired with the cloud of the same stamp (the UGV
// planner stamps its path with its cloud's stamp; max_skew_s allows for
// rounding); each pair gives one UAV path and one status. A UGV path that is not
// valid, or empty, makes the UAV hold: an empty UAV path with the UGV's status
// (PATH_BLOCKED or PATH_INVALID) and the reason. docs/components/uav_planner.md.
#include <chrono>
#include <exception>
#include <memory>
#include <optional>
#include <string>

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
  double max_skew_s = 0.001;
  UavPlannerParams planner;

  void declare(core::ParameterDeclaration& d) {
    d.field("max_skew_s", max_skew_s,
            "largest |UGV path stamp - cloud stamp| of a pair; paths without a cloud that "
            "close are not planned on [s]")
        .range(0.0, 1.0);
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
  static constexpr core::QoS kPathQoS{core::Reliability::kReliable, core::Durability::kVolatile,
                                      1, core::WhenBusy::kKeepLatest};
  static constexpr core::QoS kStatusQoS{core::Reliability::kReliable,
                                        core::Durability::kVolatile, 10,
                                        core::WhenBusy::kKeepLatest};

  explicit FlispUavPlannerComponent(core::ComponentContext& context)
      : Component(context),
        params_(declare_parameters<FlispUavPlannerParams>()),
        planner_(params_.planner) {
    path_out_ = declare_output<msg::Path>("path", kPathQoS);
    status_out_ = declare_output<msg::PlannerStatus>("status", kStatusQoS);
    sync_ = declare_synchronized_inputs<msg::Path, msg::PointCloud>(
        "ugv_path", "cloud", params_.max_skew_s,
        [this](const core::MessagePtr<msg::Path>& ugv_path,
               const core::MessagePtr<msg::PointCloud>& cloud) { on_pair(*ugv_path, *cloud); },
        kUgvPathQoS, kCloudQoS);
  }

  void start() override {
    log().info(core::cat("planning the UAV on UGV paths paired with clouds within ",
                         params_.max_skew_s, " s"));
  }

 private:
  using SteadyClock = std::chrono::steady_clock;

  void on_pair(const msg::Path& ugv_path, const msg::PointCloud& cloud) {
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
    UavPlan plan;
    try {
      plan = planner_.plan(positions_of(ugv_path), view, up);
    } catch (const std::exception& error) {
      return publish_holding(header, msg::PATH_INVALID, msg::PLANNER_FAILED,
                             std::string("the planner threw: ") + error.what(),
                             seconds_since(started), {});
    }
    const msg::PlannerState state = planner_state_of(plan.status);
    path_out_.publish(make_uav_path(plan, header, up));
    status_out_.publish(make_uav_status(header, state, plan.reason, seconds_since(started),
                                        plan.timings));
    note_state(state, plan.reason);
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
  std::shared_ptr<core::NearestStampSync<msg::Path, msg::PointCloud>> sync_;
  std::optional<msg::PlannerState> state_;
};

}  // namespace flisp::uav

FLISP_REGISTER_COMPONENT("uav/flisp_planner", flisp::uav::FlispUavPlannerComponent,
                         "FLISP UAV planner: UGV path + LiDAR cloud (same stamp) -> UAV path "
                         "(dive under sluice gates, around obstacles) and planner status")
