// Test harness of uav/flisp_planner hosted by the framework: a feeder that
// publishes what a test queues (UGV odometry, clouds, UGV paths, centrelines) in
// order, one every 5 ms, and a sink that keeps the planner's paths and statuses.
// Include from exactly one .cc per test executable: it registers the two
// components (test/uav_feeder, test/uav_sink).
#pragma once

#include <deque>
#include <mutex>
#include <optional>
#include <utility>
#include <variant>
#include <vector>

#include "core/clock.h"
#include "core/component.h"
#include "core/component_registry.h"
#include "flisp/msg/geometry.h"
#include "flisp/msg/path.h"
#include "flisp/msg/planner_status.h"
#include "flisp/msg/point_cloud.h"

namespace flisp::uav::test {

// What the feeder publishes: UGV odometry, a cloud, a UGV path or a centreline.
struct Centreline {
  msg::Path path;
};
// Not a message: the feeder sends nothing more until the planner has answered the
// frame stamped `stamp` (its inputs keep the latest frame, so frames sent while
// it is busy on a loaded machine would replace each other).
struct AwaitAnswer {
  core::TimeNs stamp;
};
using Outgoing = std::variant<msg::Odometry, msg::PointCloud, msg::Path, Centreline, AwaitAnswer>;

struct Exchange {
  std::mutex mutex;
  std::deque<Outgoing> outbox;
  std::vector<msg::Path> paths;
  std::vector<msg::PlannerStatus> statuses;
  void send(Outgoing m) {
    std::lock_guard<std::mutex> lock(mutex);
    outbox.push_back(std::move(m));
  }
  std::optional<std::pair<msg::Path, msg::PlannerStatus>> result(core::TimeNs stamp) {
    std::lock_guard<std::mutex> lock(mutex);
    return result_locked(stamp);
  }
  std::optional<std::pair<msg::Path, msg::PlannerStatus>> result_locked(core::TimeNs stamp) const {
    std::optional<msg::Path> path;
    for (const msg::Path& p : paths) {
      if (core::stamp_of(p) == stamp) path = p;
    }
    for (const msg::PlannerStatus& s : statuses) {
      if (path && core::stamp_of(s) == stamp) return std::make_pair(*path, s);
    }
    return std::nullopt;
  }
};

inline Exchange& exchange() {
  static Exchange instance;
  return instance;
}

// Publishes the queued messages in order, one every 5 ms, waiting at each AwaitAnswer.
class UavFeeder : public core::Component {
 public:
  explicit UavFeeder(core::ComponentContext& context) : Component(context) {
    odometry_ = declare_output<msg::Odometry>("odometry");
    cloud_ = declare_output<msg::PointCloud>("cloud");
    path_ = declare_output<msg::Path>("ugv_path");
    centreline_ = declare_output<msg::Path>("centreline");
    declare_timer("feed", 0.005, [this] {
      std::optional<Outgoing> next;
      {
        std::lock_guard<std::mutex> lock(exchange().mutex);
        auto& outbox = exchange().outbox;
        while (!outbox.empty()) {
          const auto* await = std::get_if<AwaitAnswer>(&outbox.front());
          if (await == nullptr) break;
          if (!exchange().result_locked(await->stamp)) return;
          outbox.pop_front();
        }
        if (outbox.empty()) return;
        next = std::move(outbox.front());
        outbox.pop_front();
      }
      if (auto* odometry = std::get_if<msg::Odometry>(&*next)) {
        odometry_.publish(std::move(*odometry));
      } else if (auto* cloud = std::get_if<msg::PointCloud>(&*next)) {
        cloud_.publish(std::move(*cloud));
      } else if (auto* path = std::get_if<msg::Path>(&*next)) {
        path_.publish(std::move(*path));
      } else if (auto* centreline = std::get_if<Centreline>(&*next)) {
        centreline_.publish(std::move(centreline->path));
      }
    });
  }

 private:
  core::Output<msg::Odometry> odometry_;
  core::Output<msg::PointCloud> cloud_;
  core::Output<msg::Path> path_;
  core::Output<msg::Path> centreline_;
};

class UavSink : public core::Component {
 public:
  explicit UavSink(core::ComponentContext& context) : Component(context) {
    const core::QoS queue{core::Reliability::kReliable, core::Durability::kVolatile, 50,
                          core::WhenBusy::kQueue};
    declare_input<msg::Path>(
        "path",
        [](const core::MessagePtr<msg::Path>& p) {
          std::lock_guard<std::mutex> lock(exchange().mutex);
          exchange().paths.push_back(*p);
        },
        queue);
    declare_input<msg::PlannerStatus>(
        "status",
        [](const core::MessagePtr<msg::PlannerStatus>& s) {
          std::lock_guard<std::mutex> lock(exchange().mutex);
          exchange().statuses.push_back(*s);
        },
        queue);
  }
};

}  // namespace flisp::uav::test

FLISP_REGISTER_COMPONENT("test/uav_feeder", flisp::uav::test::UavFeeder,
                         "publishes the odometry, clouds, UGV paths and centrelines a test queues")
FLISP_REGISTER_COMPONENT("test/uav_sink", flisp::uav::test::UavSink,
                         "keeps the UAV planner's paths and statuses")
