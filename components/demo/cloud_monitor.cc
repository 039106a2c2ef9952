// demo/cloud_monitor: prints, once per period, what arrives on its cloud input:
// how many clouds, their size, their age on arrival and any sequence gaps.
#include <algorithm>
#include <cmath>
#include <vector>

#include "components/point_cloud_utils/point_cloud_fields.h"
#include "core/component.h"
#include "core/component_registry.h"

namespace flisp::demo {

struct CloudMonitorParams {
  double report_period_s = 1.0;

  void declare(core::ParameterDeclaration& d) {
    d.field("report_period_s", report_period_s, "time between reports [s]").range(0.01, 3600.0);
  }
};

class CloudMonitor : public core::Component {
 public:
  explicit CloudMonitor(core::ComponentContext& context)
      : Component(context), params_(declare_parameters<CloudMonitorParams>()) {
    declare_input<msg::PointCloud>(
        "cloud", [this](const core::MessagePtr<msg::PointCloud>& cloud) { on_cloud(*cloud); },
        core::QoS{core::Reliability::kReliable, core::Durability::kVolatile, 4,
                  core::WhenBusy::kQueue});
    declare_timer("report", params_.report_period_s, [this] { report(); });
  }

 private:
  void on_cloud(const msg::PointCloud& cloud) {
    const std::string problem = cloud::check_geometry(cloud);
    if (!problem.empty()) {
      ++malformed_;
      log().warn("malformed cloud seq " + std::to_string(cloud.header().seq()) + ": " + problem);
      return;
    }
    if (received_ > 0 && cloud.header().seq() != last_seq_ + 1) {
      gaps_ += cloud.header().seq() > last_seq_ ? cloud.header().seq() - last_seq_ - 1 : 1;
    }
    last_seq_ = cloud.header().seq();
    ++received_;
    ++period_count_;
    last_points_ = cloud::count_finite_points(cloud);
    last_width_ = cloud.width();
    last_height_ = cloud.height();
    ages_s_.push_back(core::ns_to_seconds(clock().now() - core::from_msg_time(cloud.header().stamp())));
  }

  void report() {
    double age_p50_ms = 0.0;
    if (!ages_s_.empty()) {
      std::nth_element(ages_s_.begin(), ages_s_.begin() + ages_s_.size() / 2, ages_s_.end());
      age_p50_ms = ages_s_[ages_s_.size() / 2] * 1e3;
    }
    log().info(core::cat("clouds: ", period_count_, " in the last period, ", received_,
                         " in all; last ", last_height_, "x", last_width_, " with ", last_points_,
                         " valid points; age p50 ", age_p50_ms, " ms; sequence gaps ", gaps_,
                         "; malformed ", malformed_));
    period_count_ = 0;
    ages_s_.clear();
  }

  CloudMonitorParams params_;
  uint64_t received_ = 0;
  uint64_t period_count_ = 0;
  uint64_t gaps_ = 0;
  uint64_t malformed_ = 0;
  uint32_t last_seq_ = 0;
  std::size_t last_points_ = 0;
  uint32_t last_width_ = 0;
  uint32_t last_height_ = 0;
  std::vector<double> ages_s_;
};

}  // namespace flisp::demo

FLISP_REGISTER_COMPONENT("demo/cloud_monitor", flisp::demo::CloudMonitor,
                         "reports the clouds it receives: count, size, age, sequence gaps")
