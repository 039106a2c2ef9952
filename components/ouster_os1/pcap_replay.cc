#include "components/ouster_os1/pcap_replay.h"

#include <chrono>

namespace flisp::ouster {

PcapReplay::PcapReplay(const std::string& path, uint16_t lidar_port, uint16_t imu_port, double rate)
    : file_(path), lidar_port_(lidar_port), imu_port_(imu_port), rate_(rate) {}

PcapReplay::~PcapReplay() { stop(); }

void PcapReplay::start(PacketHandlers handlers) {
  thread_ = std::thread([this, handlers = std::move(handlers)] { run(handlers); });
}

void PcapReplay::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

ExtractorStats PcapReplay::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

void PcapReplay::run(PacketHandlers handlers) {
  UdpExtractor extractor(file_.link_type(), file_.big_endian());
  PcapRecord record;
  std::string error;
  bool have_first = false;
  int64_t first_capture_ns = 0;
  const auto started = std::chrono::steady_clock::now();
  try {
    while (file_.next(record)) {
      const std::optional<UdpDatagram> datagram = extractor.add(record);
      {
        std::unique_lock<std::mutex> lock(mutex_);
        stats_ = extractor.stats();
        if (stopping_) return;
        if (datagram && rate_ > 0.0) {
          if (!have_first) first_capture_ns = datagram->timestamp_ns;
          have_first = true;
          const auto due = started + std::chrono::nanoseconds(static_cast<int64_t>(
                                         (datagram->timestamp_ns - first_capture_ns) / rate_));
          if (wake_.wait_until(lock, due, [this] { return stopping_; })) return;
        }
      }
      if (!datagram) continue;
      if (datagram->destination_port == lidar_port_) {
        handlers.lidar(datagram->payload.data(), datagram->payload.size());
      } else if (datagram->destination_port == imu_port_) {
        handlers.imu(datagram->payload.data(), datagram->payload.size());
      } else {
        ++other_ports_;
      }
    }
  } catch (const PcapError& e) {
    error = e.what();
  }
  extractor.finish();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stats_ = extractor.stats();
  }
  handlers.ended(error);
}

}  // namespace flisp::ouster
