// Test harness of ugv/flisp_planner: tunnel scans as flisp::msg::PointCloud in
// any layout, IMU messages, and two test components, a feeder that publishes
// what a test queues and a sink that keeps the planner's paths, centrelines and
// statuses.
// Each executable that includes this registers the two components once
// (FLISP_PLANNER_HARNESS_COMPONENTS in exactly one .cc).
#pragma once

#include <algorithm>
#include <chrono>
#include <cstring>
#include <deque>
#include <mutex>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "components/point_cloud_utils/point_cloud_fields.h"
#include "core/clock.h"
#include "core/component.h"
#include "flisp/msg/imu.h"
#include "flisp/msg/path.h"
#include "flisp/msg/planner_status.h"
#include "flisp/msg/point_cloud.h"
#include "tests/support/child_process.h"
#include "tests/ugv_planner/tunnel_scan.h"

namespace flisp::ugv::test {

using Seconds = double;

inline core::TimeNs ns(Seconds s) { return core::seconds_to_ns(s); }

/// The scan as the default driver layout: float32 x, y, z, intensity, native order.
inline msg::PointCloud to_cloud(const TunnelScan& scan, Seconds stamp,
                                const std::string& frame_id = "os_lidar") {
  msg::PointCloud cloud = cloud::make_xyzi_cloud(static_cast<uint32_t>(scan.rows),
                                                 static_cast<uint32_t>(scan.cols));
  for (uint32_t row = 0; row < scan.rows; ++row) {
    for (uint32_t col = 0; col < scan.cols; ++col) {
      const float* p = &scan.xyzi[4 * (row * scan.cols + col)];
      cloud::set_xyzi(cloud, row, col, p[0], p[1], p[2], p[3]);
    }
  }
  cloud.is_dense(false);
  cloud.header().stamp(core::to_msg_time(ns(stamp)));
  cloud.header().frame_id(frame_id);
  return cloud;
}

/// The scan in another layout: x, y, z as float64 or float32, big- or
/// little-endian, at shuffled offsets after a leading intensity and padding, and
/// rows padded past point_step * width.
inline msg::PointCloud to_cloud_as(const TunnelScan& scan, Seconds stamp, bool float64,
                                   bool big_endian, const std::string& frame_id = "os_lidar") {
  const uint32_t size = float64 ? 8 : 4;
  const uint32_t x_offset = 8 + 2 * size;  // intensity (4), padding (4), z, y, x
  const uint32_t y_offset = 8 + size;
  const uint32_t z_offset = 8;
  const uint32_t point_step = 8 + 3 * size + 4;  // trailing padding too
  msg::PointCloud cloud;
  std::vector<msg::PointField> fields;
  auto add = [&fields](const char* name, uint32_t offset, msg::PointFieldType type) {
    msg::PointField field;
    field.name(name);
    field.offset(offset);
    field.datatype(type);
    field.count(1);
    fields.push_back(field);
  };
  const msg::PointFieldType type = float64 ? msg::POINT_FIELD_FLOAT64 : msg::POINT_FIELD_FLOAT32;
  add("intensity", 0, msg::POINT_FIELD_FLOAT32);
  add("z", z_offset, type);
  add("y", y_offset, type);
  add("x", x_offset, type);
  cloud.fields(fields);
  cloud.height(static_cast<uint32_t>(scan.rows));
  cloud.width(static_cast<uint32_t>(scan.cols));
  cloud.point_step(point_step);
  cloud.row_step(point_step * cloud.width() + 12);
  cloud.is_bigendian(big_endian);
  cloud.is_dense(false);
  cloud.data().assign(static_cast<std::size_t>(cloud.row_step()) * cloud.height(), 0xAB);
  const uint16_t probe = 1;
  uint8_t first = 0;
  std::memcpy(&first, &probe, 1);
  const bool swap = big_endian != (first == 0);
  auto put = [&](uint8_t* at, float value) {
    uint8_t raw[8];
    if (float64) {
      const double v = value;
      std::memcpy(raw, &v, 8);
    } else {
      std::memcpy(raw, &value, 4);
    }
    if (swap) std::reverse(raw, raw + size);
    std::memcpy(at, raw, size);
  };
  for (uint32_t row = 0; row < scan.rows; ++row) {
    for (uint32_t col = 0; col < scan.cols; ++col) {
      const float* p = &scan.xyzi[4 * (row * scan.cols + col)];
      uint8_t* point = cloud.data().data() + static_cast<std::size_t>(row) * cloud.row_step() +
                       static_cast<std::size_t>(col) * point_step;
      put(point + x_offset, p[0]);
      put(point + y_offset, p[1]);
      put(point + z_offset, p[2]);
    }
  }
  cloud.header().stamp(core::to_msg_time(ns(stamp)));
  cloud.header().frame_id(frame_id);
  return cloud;
}

inline msg::Imu imu_at(Seconds stamp, const Eigen::Vector3d& specific_force,
                       const std::string& frame_id = "os_imu") {
  msg::Imu imu;
  imu.header().stamp(core::to_msg_time(ns(stamp)));
  imu.header().frame_id(frame_id);
  imu.linear_acceleration().x(specific_force.x());
  imu.linear_acceleration().y(specific_force.y());
  imu.linear_acceleration().z(specific_force.z());
  imu.orientation_covariance()[0] = -1.0;
  return imu;
}

/// What the feeder publishes and the sink received, shared with the test thread.
struct Harness {
  std::mutex mutex;
  std::deque<std::variant<msg::PointCloud, msg::Imu>> outbox;
  std::vector<core::MessagePtr<msg::Path>> paths;
  std::vector<core::MessagePtr<msg::Path>> centrelines;
  std::vector<core::MessagePtr<msg::PlannerStatus>> statuses;

  void reset() {
    std::lock_guard<std::mutex> lock(mutex);
    outbox.clear();
    paths.clear();
    centrelines.clear();
    statuses.clear();
  }
  void send(msg::PointCloud cloud) {
    std::lock_guard<std::mutex> lock(mutex);
    outbox.emplace_back(std::move(cloud));
  }
  void send(msg::Imu imu) {
    std::lock_guard<std::mutex> lock(mutex);
    outbox.emplace_back(std::move(imu));
  }
  bool sent_all() {
    std::lock_guard<std::mutex> lock(mutex);
    return outbox.empty();
  }
  template <class T>
  static std::optional<T> find(const std::vector<core::MessagePtr<T>>& messages,
                               core::TimeNs stamp) {
    for (const auto& m : messages) {
      if (core::stamp_of(*m) == stamp) return *m;
    }
    return std::nullopt;
  }
  std::optional<msg::Path> path_at(Seconds stamp) {
    std::lock_guard<std::mutex> lock(mutex);
    return find(paths, ns(stamp));
  }
  std::optional<msg::Path> centreline_at(Seconds stamp) {
    std::lock_guard<std::mutex> lock(mutex);
    return find(centrelines, ns(stamp));
  }
  std::optional<msg::PlannerStatus> status_at(Seconds stamp) {
    std::lock_guard<std::mutex> lock(mutex);
    return find(statuses, ns(stamp));
  }
  /// The first status (and the path published with it) in `state`.
  std::optional<std::pair<msg::PlannerStatus, msg::Path>> first_in(msg::PlannerState state) {
    std::lock_guard<std::mutex> lock(mutex);
    for (const auto& s : statuses) {
      if (s->state() != state) continue;
      if (auto path = find(paths, core::stamp_of(*s))) return std::make_pair(*s, *path);
    }
    return std::nullopt;
  }
  /// Waits until the path, the centreline and the status stamped `stamp` have arrived.
  bool wait_for(Seconds stamp, std::chrono::milliseconds timeout = std::chrono::seconds(20)) {
    return flisp::test::wait_until(
        [&] { return path_at(stamp) && centreline_at(stamp) && status_at(stamp); }, timeout);
  }
  /// Waits for the path and the status only: a baseline planner has no centreline.
  bool wait_for_path(Seconds stamp, std::chrono::milliseconds timeout = std::chrono::seconds(20)) {
    return flisp::test::wait_until([&] { return path_at(stamp) && status_at(stamp); }, timeout);
  }
};

inline Harness& harness() {
  static Harness instance;
  return instance;
}

/// Publishes the queued messages, one every 2 ms, in order.
class PlannerFeeder : public core::Component {
 public:
  explicit PlannerFeeder(core::ComponentContext& context) : Component(context) {
    cloud_ = declare_output<msg::PointCloud>("cloud");
    imu_ = declare_output<msg::Imu>("imu");
    declare_timer("feed", 0.002, [this] { feed(); });
  }

 private:
  void feed() {
    std::optional<std::variant<msg::PointCloud, msg::Imu>> next;
    {
      Harness& h = harness();
      std::lock_guard<std::mutex> lock(h.mutex);
      if (h.outbox.empty()) return;
      next = std::move(h.outbox.front());
      h.outbox.pop_front();
    }
    if (auto* cloud = std::get_if<msg::PointCloud>(&*next)) {
      cloud_.publish(std::move(*cloud));
    } else {
      imu_.publish(std::get<msg::Imu>(std::move(*next)));
    }
  }
  core::Output<msg::PointCloud> cloud_;
  core::Output<msg::Imu> imu_;
};

/// Keeps every path, centreline and status.
class PlannerSink : public core::Component {
 public:
  explicit PlannerSink(core::ComponentContext& context) : Component(context) {
    const core::QoS queue{core::Reliability::kReliable, core::Durability::kVolatile, 100,
                          core::WhenBusy::kQueue};
    declare_input<msg::Path>(
        "path",
        [](const core::MessagePtr<msg::Path>& path) {
          std::lock_guard<std::mutex> lock(harness().mutex);
          harness().paths.push_back(path);
        },
        queue);
    declare_input<msg::Path>(
        "centreline",
        [](const core::MessagePtr<msg::Path>& centreline) {
          std::lock_guard<std::mutex> lock(harness().mutex);
          harness().centrelines.push_back(centreline);
        },
        queue);
    declare_input<msg::PlannerStatus>(
        "status",
        [](const core::MessagePtr<msg::PlannerStatus>& status) {
          std::lock_guard<std::mutex> lock(harness().mutex);
          harness().statuses.push_back(status);
        },
        queue);
  }
};

}  // namespace flisp::ugv::test

#ifdef FLISP_PLANNER_HARNESS_COMPONENTS
#include "core/component_registry.h"
FLISP_REGISTER_COMPONENT("test/planner_feeder", flisp::ugv::test::PlannerFeeder,
                         "publishes the clouds and IMU samples a test queues")
FLISP_REGISTER_COMPONENT("test/planner_sink", flisp::ugv::test::PlannerSink,
                         "keeps the planner's paths, centrelines and statuses")
#endif
