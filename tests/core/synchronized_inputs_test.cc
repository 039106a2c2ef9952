// Multi-input handlers declared by a component, running in a process: the
// approximate-time pairing of two inputs and latest-of-each. DDS domain 32.
#include <catch2/catch.hpp>

#include <mutex>
#include <vector>

#include "core/component.h"
#include "core/component_registry.h"
#include "core/deployment.h"
#include "core/runtime/process.h"
#include "flisp/msg/geometry.h"
#include "flisp/msg/imu.h"
#include "tests/support/child_process.h"

namespace {
using flisp::core::MessagePtr;
using flisp::msg::Imu;
using flisp::msg::PoseStamped;

// Publishes a pose every 50 ms and an IMU sample every 10 ms, stamped on one
// simulated grid (counter-based, so stamps are exact).
class GridSource : public flisp::core::Component {
 public:
  explicit GridSource(flisp::core::ComponentContext& context) : Component(context) {
    poses_ = declare_output<PoseStamped>("poses");
    imu_ = declare_output<Imu>("imu");
    declare_timer("tick", 0.002, [this] {
      const flisp::core::TimeNs stamp = static_cast<flisp::core::TimeNs>(tick_) * 10000000;  // 10 ms
      if (tick_ < 100) {
        Imu imu;
        imu.header().stamp(flisp::core::to_msg_time(stamp + 1000000));  // IMU 1 ms late
        imu_.publish(imu);
        if (tick_ % 5 == 0) {
          PoseStamped pose;
          pose.header().stamp(flisp::core::to_msg_time(stamp));
          poses_.publish(pose);
        }
      }
      ++tick_;
    });
  }

 private:
  flisp::core::Output<PoseStamped> poses_;
  flisp::core::Output<Imu> imu_;
  int tick_ = 0;
};

std::mutex pairs_mutex;
std::vector<std::pair<flisp::core::TimeNs, flisp::core::TimeNs>> synced;  // pose, imu stamps
std::size_t latest_calls = 0;

class PairingSink : public flisp::core::Component {
 public:
  explicit PairingSink(flisp::core::ComponentContext& context) : Component(context) {
    const flisp::core::QoS queue{flisp::core::Reliability::kReliable,
                                 flisp::core::Durability::kVolatile, 50,
                                 flisp::core::WhenBusy::kQueue};
    declare_synchronized_inputs<PoseStamped, Imu>(
        "poses", "imu", 0.004,
        [](const MessagePtr<PoseStamped>& pose, const MessagePtr<Imu>& imu) {
          std::lock_guard<std::mutex> lock(pairs_mutex);
          synced.emplace_back(flisp::core::stamp_of(*pose), flisp::core::stamp_of(*imu));
        },
        queue, queue);
    declare_latest_of_each<PoseStamped, Imu>(
        "latest_poses", "latest_imu",
        [](const MessagePtr<PoseStamped>&, const MessagePtr<Imu>&) {
          std::lock_guard<std::mutex> lock(pairs_mutex);
          ++latest_calls;
        },
        queue, queue);
  }
};
}  // namespace

FLISP_REGISTER_COMPONENT("test/grid_source", GridSource, "poses at 20 Hz, IMU at 100 Hz")
FLISP_REGISTER_COMPONENT("test/pairing_sink", PairingSink, "pairs poses with IMU samples")

TEST_CASE("a component pairs each pose with the IMU sample nearest in stamp") {
  const auto deployment = flisp::core::parse_deployment(R"(
name: synchronized
domain_id: 32
transport: {interfaces: [127.0.0.1]}
processes:
  - name: only
    components:
      - {name: source, type: test/grid_source}
      - name: sink
        type: test/pairing_sink
        remap: {latest_poses: poses, latest_imu: imu}
)", "synchronized.yaml");
  flisp::core::runtime::Process process(deployment, "only");
  process.start();
  REQUIRE(flisp::test::wait_until(
      [] {
        std::lock_guard<std::mutex> lock(pairs_mutex);
        return synced.size() >= 19;
      },
      std::chrono::seconds(20)));
  process.stop();
  std::lock_guard<std::mutex> lock(pairs_mutex);
  for (const auto& [pose, imu] : synced) CHECK(imu - pose == 1000000);  // the 1 ms-late sample
  CHECK(latest_calls >= 100);  // once per arrival after both inputs delivered
}
