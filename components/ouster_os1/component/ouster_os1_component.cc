// ouster/os1: the Ouster OS1-64 driver (docs/components/ouster_os1.md), a thin
// adapter around the plain library of components/ouster_os1: a packet source
// (live UDP or a pcap capture) runs its own thread, which assembles sweeps,
// projects them into organized clouds and publishes them and the IMU samples
// from that one thread (so each output's header.seq stays in order). The
// executor's timer only logs the statistics, so packet handling never waits
// for a handler of the component.
#include <algorithm>
#include <array>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "components/ouster_os1/component/ouster_os1_params.h"
#include "components/ouster_os1/frame_assembler.h"
#include "components/ouster_os1/imu_packet.h"
#include "components/ouster_os1/os1_cloud.h"
#include "components/ouster_os1/pcap_replay.h"
#include "components/ouster_os1/udp_packet_receiver.h"
#include "core/component.h"
#include "core/component_registry.h"
#include "flisp/msg/imu.h"
#include "flisp/msg/point_cloud.h"

namespace flisp::ouster {
namespace {

// The process's exit status when pcap.shutdown_at_end meets a malformed capture.
constexpr int kMalformedCaptureStatus = 80;

const core::QoS kCloudQoS{core::Reliability::kReliable, core::Durability::kVolatile, 2,
                          core::WhenBusy::kKeepLatest};
const core::QoS kImuQoS{core::Reliability::kReliable, core::Durability::kVolatile, 100,
                        core::WhenBusy::kQueue};

std::unique_ptr<PacketSource> open_source(const OusterOs1Params& params) {
  try {
    if (!params.pcap_file.empty()) {
      return std::make_unique<PcapReplay>(params.pcap_file,
                                          static_cast<uint16_t>(params.lidar_port),
                                          static_cast<uint16_t>(params.imu_port), params.pcap_rate);
    }
    return std::make_unique<UdpPacketReceiver>(params.bind_address,
                                               static_cast<uint16_t>(params.lidar_port),
                                               static_cast<uint16_t>(params.imu_port));
  } catch (const std::runtime_error& error) {
    throw core::ConfigError({}, std::string("ouster/os1: parameter ") +
                                    (params.pcap_file.empty() ? "udp: " : "pcap.file: ") +
                                    error.what());
  }
}

// The counters the source thread updates and the timer reads.
struct Counters {
  AssemblerStats lidar;
  uint64_t imu_packets = 0;
  uint64_t bad_imu_packets = 0;
  std::string last_rejection;        // why the newest refused datagram was refused
  std::optional<std::string> ended;  // the source ended: "" at the end of a capture, or the error
};

}  // namespace

class OusterOs1 : public core::Component {
 public:
  explicit OusterOs1(core::ComponentContext& context)
      : Component(context),
        params_(declare_parameters<OusterOs1Params>()),
        projector_(params_.intrinsics(), static_cast<int>(params_.columns)),
        assembler_(static_cast<int>(params_.columns),
                   [this](const LidarScan& scan) { publish_scan(scan); }),
        source_(open_source(params_)) {
    cloud_out_ = declare_output<msg::PointCloud>("cloud", kCloudQoS);
    imu_out_ = declare_output<msg::Imu>("imu", kImuQoS);
    declare_timer("statistics", params_.statistics_period_s, [this] { report(); });
  }

  void start() override {
    PacketHandlers handlers;
    handlers.lidar = [this](const uint8_t* data, std::size_t size) { on_lidar(data, size); };
    handlers.imu = [this](const uint8_t* data, std::size_t size) { on_imu(data, size); };
    handlers.ended = [this](const std::string& error) { on_end(error); };
    try {
      source_->start(std::move(handlers));
    } catch (const std::runtime_error& error) {
      // A port in use: the component fails and `flisp launch` restarts the process.
      throw std::runtime_error(std::string("ouster/os1: parameter udp: ") + error.what());
    }
    if (const auto* udp = dynamic_cast<const UdpPacketReceiver*>(source_.get())) {
      const int wanted =
          4 * static_cast<int>(params_.columns / kColumnsPerPacket * kLidarPacketBytes);
      if (udp->receive_buffer_bytes() < wanted) {
        log().warn(core::cat("the lidar socket's receive buffer is ", udp->receive_buffer_bytes(),
                             " bytes, under four sweeps (", wanted,
                             "): raise net.core.rmem_max or packets will be lost when this "
                             "process is late"));
      }
    }
  }

  void stop() override {
    source_->stop();
    report();
    log().info("statistics: " + counters().lidar.summary());
  }

 private:
  // --- the source's thread ---
  void on_lidar(const uint8_t* data, std::size_t size) {
    const PacketRejection rejection = assembler_.add_packet(data, size);
    std::lock_guard<std::mutex> lock(mutex_);
    counters_.lidar = assembler_.stats();
    if (rejection) counters_.last_rejection = *rejection;
  }

  void publish_scan(const LidarScan& scan) {
    msg::PointCloud cloud = projector_.project(scan, params_.frame_id);
    if (params_.stamp == "host") {
      const uint64_t newest = *std::max_element(scan.timestamp_ns.begin(), scan.timestamp_ns.end());
      cloud.header().stamp(
          core::to_msg_time(core::from_msg_time(cloud.header().stamp()) + host_offset_ns(newest)));
    }
    cloud_out_.publish(std::move(cloud));
  }

  void on_imu(const uint8_t* data, std::size_t size) {
    const std::optional<ImuSample> sample = parse_imu_packet(data, size);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++counters_.imu_packets;
      if (!sample) {
        ++counters_.bad_imu_packets;
        counters_.last_rejection = std::to_string(size) + "-byte datagram on the IMU port: an " +
                                   "IMU packet has " + std::to_string(kImuPacketBytes) + " bytes";
        return;
      }
    }
    msg::Imu imu;
    core::TimeNs stamp = static_cast<core::TimeNs>(sample->gyro_ts_ns);
    if (params_.stamp == "host") stamp += host_offset_ns(sample->gyro_ts_ns);
    imu.header().stamp(core::to_msg_time(stamp));
    imu.header().frame_id(params_.imu_frame_id);
    imu.orientation().w(1.0);
    std::array<double, 9> no_orientation{};
    no_orientation[0] = -1.0;  // the OS1 estimates no attitude
    imu.orientation_covariance(no_orientation);
    imu.angular_velocity().x(sample->angular_velocity_rps[0]);
    imu.angular_velocity().y(sample->angular_velocity_rps[1]);
    imu.angular_velocity().z(sample->angular_velocity_rps[2]);
    imu.linear_acceleration().x(sample->acceleration_mps2[0]);
    imu.linear_acceleration().y(sample->acceleration_mps2[1]);
    imu.linear_acceleration().z(sample->acceleration_mps2[2]);
    imu_out_.publish(std::move(imu));
  }

  void on_end(const std::string& error) {
    assembler_.flush();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      counters_.lidar = assembler_.stats();
      counters_.ended = error;
    }
    if (!params_.pcap_file.empty() && params_.pcap_shutdown_at_end) {
      request_shutdown(error.empty() ? "capture " + params_.pcap_file + " replayed" : error,
                       error.empty() ? 0 : kMalformedCaptureStatus);
    }
  }

  // Host time minus sensor time for a packet stamped `sensor_ns`, received now.
  core::TimeNs host_offset_ns(uint64_t sensor_ns) const {
    return clock().now() - static_cast<core::TimeNs>(sensor_ns);
  }

  // --- the executor ---
  Counters counters() {
    std::lock_guard<std::mutex> lock(mutex_);
    return counters_;
  }

  void report() {
    const Counters now = counters();
    const AssemblerStats& s = now.lidar;
    const AssemblerStats& before = reported_.lidar;
    if (s.frames > 0 && before.frames == 0) {
      log().info(
          core::cat("first frame: ", params_.columns, " columns, stamps from the ", params_.stamp));
    }
    const uint64_t new_bad = (s.bad_size_packets - before.bad_size_packets) +
                             (now.bad_imu_packets - reported_.bad_imu_packets);
    const uint64_t new_lost = s.lost_packets - before.lost_packets;
    const uint64_t new_incomplete = s.incomplete_frames - before.incomplete_frames;
    const uint64_t new_other =
        (s.bad_columns - before.bad_columns) + (s.duplicate_packets - before.duplicate_packets) +
        (s.late_packets - before.late_packets) + (s.frame_id_jumps - before.frame_id_jumps);
    if (new_bad + new_lost + new_incomplete + new_other > 0) {
      log().warn(core::cat("since the last report: ", new_lost, " packets lost, ", new_incomplete,
                           " incomplete frames, ", new_bad, " bad packets",
                           now.last_rejection.empty() ? "" : " (last: " + now.last_rejection + ")",
                           "; totals: ", s.summary(), "; IMU ", now.imu_packets, " packets, ",
                           now.bad_imu_packets, " bad"));
    }
    if (now.ended && !reported_.ended) {
      if (now.ended->empty()) {
        log().info("capture " + params_.pcap_file + " replayed: " + s.summary());
      } else {
        log().error(std::string(params_.pcap_file.empty() ? "UDP receiving" : "capture replay") +
                    " stopped: " + *now.ended + "; before it: " + s.summary());
      }
    }
    reported_ = now;
  }

  OusterOs1Params params_;
  CloudProjector projector_;
  FrameAssembler assembler_;  // the source's thread only
  std::unique_ptr<PacketSource> source_;
  core::Output<msg::PointCloud> cloud_out_;
  core::Output<msg::Imu> imu_out_;
  std::mutex mutex_;
  Counters counters_;  // under mutex_
  Counters reported_;  // the executor's: what the last report saw
};

}  // namespace flisp::ouster

FLISP_REGISTER_COMPONENT("ouster/os1", flisp::ouster::OusterOs1,
                         "Ouster OS1-64 driver: LEGACY lidar and IMU packets from UDP or a pcap "
                         "capture into organized clouds and IMU samples")
