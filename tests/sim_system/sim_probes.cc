#include "tests/sim_system/sim_probes.h"

#include <cmath>
#include <cstring>
#include <type_traits>

#include "core/component.h"
#include "core/component_registry.h"
#include "flisp/msg/geometry.h"
#include "flisp/msg/gimbal.h"
#include "flisp/msg/image.h"
#include "flisp/msg/imu.h"
#include "flisp/msg/point_cloud.h"
#include "flisp/msg/velocity.h"

namespace flisp::sim::test {
namespace {

std::mutex digest_mutex;
Digest digest;

class Fnv1a {
 public:
  void bytes(const void* data, std::size_t size) {
    const auto* p = static_cast<const uint8_t*>(data);
    for (std::size_t i = 0; i < size; ++i) hash_ = (hash_ ^ p[i]) * 1099511628211ull;
  }
  void number(double v) { bytes(&v, sizeof v); }
  void vector(const msg::Vector3& v) {
    number(v.x());
    number(v.y());
    number(v.z());
  }
  uint64_t value() const { return hash_; }

 private:
  uint64_t hash_ = 1469598103934665603ull;
};

uint64_t hash_of(const msg::PointCloud& m) {
  Fnv1a h;
  h.bytes(m.data().data(), m.data().size());
  return h.value();
}
uint64_t hash_of(const msg::Odometry& m) {
  Fnv1a h;
  h.vector(m.pose().position());
  h.number(m.pose().orientation().x());
  h.number(m.pose().orientation().y());
  h.number(m.pose().orientation().z());
  h.number(m.pose().orientation().w());
  h.vector(m.twist().linear());
  h.vector(m.twist().angular());
  return h.value();
}
uint64_t hash_of(const msg::Imu& m) {
  Fnv1a h;
  h.vector(m.linear_acceleration());
  h.vector(m.angular_velocity());
  return h.value();
}
uint64_t hash_of(const msg::Image& m) {
  Fnv1a h;
  h.bytes(m.data().data(), m.data().size());
  return h.value();
}
uint64_t hash_of(const msg::GimbalState& m) {
  Fnv1a h;
  h.number(m.pan());
  h.number(m.tilt());
  return h.value();
}

constexpr core::QoS kEveryMessage{core::Reliability::kReliable, core::Durability::kVolatile, 1000,
                                  core::WhenBusy::kQueue};
// PointCloud is a bounded type (idl/point_cloud.idl): Fast DDS sizes a
// reader's pool by depth x 16 MiB, so clouds get a short queue (the handler
// is quick; the queue only covers a busy moment).
constexpr core::QoS kEveryCloud{core::Reliability::kReliable, core::Durability::kVolatile, 8,
                                core::WhenBusy::kQueue};
// Camera and gimbal LiDAR frames are published best-effort (only the newest
// matters), which a reliable reader would not match.
constexpr core::QoS kEveryImage{core::Reliability::kBestEffort, core::Durability::kVolatile, 100,
                                core::WhenBusy::kQueue};
constexpr core::QoS kEveryGimbalCloud{core::Reliability::kBestEffort, core::Durability::kVolatile,
                                      8, core::WhenBusy::kQueue};

class DigestSink : public core::Component {
 public:
  explicit DigestSink(core::ComponentContext& context) : Component(context) {
    watch<msg::PointCloud>("cloud", kEveryCloud);
    watch<msg::Odometry>("ugv_truth");
    watch<msg::Odometry>("ugv_odometry");
    watch<msg::Imu>("imu");
    watch<msg::Odometry>("uav_truth");
    watch<msg::GimbalState>("gimbal_state");
    watch<msg::Image>("image", kEveryImage);
    watch<msg::PointCloud>("gimbal_cloud", kEveryGimbalCloud);
  }

 private:
  template <class T>
  void watch(const std::string& port, const core::QoS& qos = kEveryMessage) {
    declare_input<T>(
        port,
        [port](const core::MessagePtr<T>& m) {
          std::lock_guard<std::mutex> lock(digest_mutex);
          digest[port].emplace_back(core::stamp_of(*m), hash_of(*m));
        },
        qos);
  }
};

// Forward at 1 m/s turning gently; the UAV climbs and follows; the gimbal pans.
// Every command is a function of the simulated time only.
class SimDriver : public core::Component {
 public:
  explicit SimDriver(core::ComponentContext& context) : Component(context) {
    ugv_out_ = declare_output<msg::VelocitySetpoint>("ugv_cmd");
    uav_out_ = declare_output<msg::VelocitySetpoint>("uav_cmd");
    gimbal_out_ = declare_output<msg::GimbalCommand>("gimbal_cmd");
    declare_timer("command", 0.05, [this] { command(); });
  }

 private:
  void command() {
    const double t = clock().now_seconds();
    msg::VelocitySetpoint ugv;
    ugv.header().stamp(core::to_msg_time(clock().now()));
    ugv.header().frame_id("base_link");
    ugv.linear().x(1.0);
    ugv.angular().z(0.1 * std::sin(t));
    ugv_out_.publish(ugv);
    msg::VelocitySetpoint uav;
    uav.header() = ugv.header();
    uav.header().frame_id("world");
    uav.linear().x(1.0);
    uav.linear().z(t < 1.0 ? 0.5 : 0.0);
    uav_out_.publish(uav);
    msg::GimbalCommand gimbal;
    gimbal.header() = ugv.header();
    gimbal.pan_rate(0.2 * std::cos(t));
    gimbal.tilt_rate(0.05);
    gimbal_out_.publish(gimbal);
  }

  core::Output<msg::VelocitySetpoint> ugv_out_;
  core::Output<msg::VelocitySetpoint> uav_out_;
  core::Output<msg::GimbalCommand> gimbal_out_;
};

}  // namespace

Digest take_digest() {
  std::lock_guard<std::mutex> lock(digest_mutex);
  return digest;
}

void reset_digest() {
  std::lock_guard<std::mutex> lock(digest_mutex);
  digest.clear();
}

std::size_t digest_count(const std::string& topic) {
  std::lock_guard<std::mutex> lock(digest_mutex);
  const auto it = digest.find(topic);
  return it == digest.end() ? 0 : it->second.size();
}

}  // namespace flisp::sim::test

FLISP_REGISTER_COMPONENT("test/sim_digest", flisp::sim::test::DigestSink,
                         "keeps the stamp and a content hash of every simulator message")
FLISP_REGISTER_COMPONENT("test/sim_driver", flisp::sim::test::SimDriver,
                         "commands the simulated vehicles from simulated time alone")
