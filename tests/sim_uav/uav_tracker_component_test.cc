// sim/uav_tracker in a lock-step framework process: two scripted ground
// truths (a UGV driving and pitched, a UAV flying past it) in, the UAV in the
// UGV's body frame out, paired at one stamp. DDS domain 172.
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <mutex>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/component.h"
#include "core/component_registry.h"
#include "core/deployment.h"
#include "core/runtime/process.h"
#include "flisp/msg/geometry.h"
#include "tests/support/child_process.h"

namespace flisp::sim::test {
namespace {

using namespace std::chrono_literals;

// The scripted vehicles at time t.
Eigen::Isometry3d ugv_at(double t) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(10.0 + 0.5 * t, 1.0, 0.2);
  pose.linear() = (Eigen::AngleAxisd(0.3 + 0.1 * t, Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(-0.05, Eigen::Vector3d::UnitY()))
                      .toRotationMatrix();
  return pose;
}
Eigen::Isometry3d uav_at(double t) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(12.0 + t, 0.5, 3.0);
  pose.linear() = Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return pose;
}

struct TruthParams {
  std::string vehicle = "ugv";
  void declare(core::ParameterDeclaration& d) {
    d.field("vehicle", vehicle, "whose scripted ground truth").one_of({"ugv", "uav"});
  }
  std::string validate() const { return ""; }
};

// Ground truth as sim/ugv and sim/uav publish it: 100 Hz, frame world, child
// the body (named apart here, to see which ends up where).
class ScriptedTruth : public core::Component {
 public:
  explicit ScriptedTruth(core::ComponentContext& context)
      : Component(context), params_(declare_parameters<TruthParams>()) {
    out_ = declare_output<msg::Odometry>("ground_truth");
    declare_timer("step", 0.01, [this] { publish(); });
  }

 private:
  void publish() {
    const bool ugv = params_.vehicle == "ugv";
    const double t = clock().now_seconds();
    const Eigen::Isometry3d pose = ugv ? ugv_at(t) : uav_at(t);
    const Eigen::Quaterniond q(pose.linear());
    msg::Odometry o;
    o.header().stamp(core::to_msg_time(clock().now()));
    o.header().frame_id("world");
    o.child_frame_id(ugv ? "ugv_base" : "uav_base");
    o.pose().position().x(pose.translation().x());
    o.pose().position().y(pose.translation().y());
    o.pose().position().z(pose.translation().z());
    o.pose().orientation().x(q.x());
    o.pose().orientation().y(q.y());
    o.pose().orientation().z(q.z());
    o.pose().orientation().w(q.w());
    o.twist().linear().x(ugv ? 0.5 : 1.2);
    out_.publish(std::move(o));
  }

  TruthParams params_;
  core::Output<msg::Odometry> out_;
};

std::mutex recorded_mutex;
std::vector<msg::Odometry> recorded;

class RelativeRecorder : public core::Component {
 public:
  explicit RelativeRecorder(core::ComponentContext& context) : Component(context) {
    declare_input<msg::Odometry>(
        "relative_pose",
        [](const core::MessagePtr<msg::Odometry>& m) {
          std::lock_guard<std::mutex> lock(recorded_mutex);
          recorded.push_back(*m);
        },
        core::QoS{core::Reliability::kReliable, core::Durability::kVolatile, 1000,
                  core::WhenBusy::kQueue});
  }
};

const char* kDeployment = R"(
name: uav_tracker_test
domain_id: 172
transport: {interfaces: [127.0.0.1]}
clock: {mode: lockstep}
processes:
  - name: only
    components:
      - name: clock
        type: core/sim_clock
        params: {step_s: 0.01, real_time_factor: 0, duration_s: 2.0, lockstep_processes: [only]}
        remap: {clock: flisp/clock, clock_ack: flisp/clock_ack}
      - {name: ugv, type: test/scripted_truth, params: {vehicle: ugv}, remap: {ground_truth: ugv/truth}}
      - {name: uav, type: test/scripted_truth, params: {vehicle: uav}, remap: {ground_truth: uav/truth}}
      - name: tracker
        type: sim/uav_tracker
        params: {rate_hz: 25}
        remap: {ugv_pose: ugv/truth, uav_pose: uav/truth, relative_pose: uav/relative}
      - {name: recorder, type: test/relative_recorder, remap: {relative_pose: uav/relative}}
)";

double seconds_of(const msg::Odometry& o) { return core::ns_to_seconds(core::stamp_of(o)); }

TEST_CASE("sim/uav_tracker gives the UAV in the UGV's body frame at the UGV pose's stamp",
          "[sim_uav_tracker]") {
  {
    std::lock_guard<std::mutex> lock(recorded_mutex);
    recorded.clear();
  }
  const core::Deployment deployment = core::parse_deployment(kDeployment, "tracker.yaml");
  core::runtime::Process process(deployment, "only");
  process.start();
  const auto count = [] {
    std::lock_guard<std::mutex> lock(recorded_mutex);
    return recorded.size();
  };
  // 2 s of simulated time at 25 Hz.
  REQUIRE(flisp::test::wait_until([&] { return count() >= 45; }, 60s));
  process.stop();

  std::lock_guard<std::mutex> lock(recorded_mutex);
  double previous = -1.0;
  for (const msg::Odometry& o : recorded) {
    const double t = seconds_of(o);
    INFO("relative pose stamped " << t << " s");
    CHECK(t > previous);
    previous = t;
    CHECK(o.header().frame_id() == "ugv_base");
    CHECK(o.child_frame_id() == "uav_base");
    const Eigen::Isometry3d expected = ugv_at(t).inverse() * uav_at(t);
    const auto& p = o.pose().position();
    CHECK((Eigen::Vector3d(p.x(), p.y(), p.z()) - expected.translation()).norm() < 1e-6);
    const auto& q = o.pose().orientation();
    CHECK(Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).angularDistance(
              Eigen::Quaterniond(expected.linear())) < 1e-6);
    CHECK(o.twist().linear().x() == 1.2);  // the UAV's own body velocity
  }
  // One per tracker tick (0.04 s), each with a UGV pose newer than the last.
  const double span = seconds_of(recorded.back()) - seconds_of(recorded.front());
  CHECK(span / (recorded.size() - 1) == Approx(0.04).margin(1e-6));
}

}  // namespace
}  // namespace flisp::sim::test

FLISP_REGISTER_COMPONENT("test/scripted_truth", flisp::sim::test::ScriptedTruth,
                         "a scripted vehicle's ground truth at 100 Hz")
FLISP_REGISTER_COMPONENT("test/relative_recorder", flisp::sim::test::RelativeRecorder,
                         "keeps the tracker's relative poses")
