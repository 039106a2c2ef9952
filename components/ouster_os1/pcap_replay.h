// Packets from a capture file (pcap_file.h, udp_extractor.h), selected by UDP
// destination port, paced by their capture timestamps times 1 / rate (rate 0:
// as fast as the handlers take them). At the end, or at the first malformed
// record, the source ends (PacketHandlers::ended) after everything before it
// was handed on.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

#include "components/ouster_os1/packet_source.h"
#include "components/ouster_os1/udp_extractor.h"

namespace flisp::ouster {

class PcapReplay : public PacketSource {
 public:
  /// Opens the file and checks its header now (PcapError); rate >= 0.
  PcapReplay(const std::string& path, uint16_t lidar_port, uint16_t imu_port, double rate);
  ~PcapReplay() override;
  PcapReplay(const PcapReplay&) = delete;
  PcapReplay& operator=(const PcapReplay&) = delete;

  void start(PacketHandlers handlers) override;
  void stop() override;
  /// What the extractor saw; read after the source ended (or stopped).
  ExtractorStats stats() const;
  /// Datagrams on neither port.
  uint64_t other_ports() const { return other_ports_; }

 private:
  void run(PacketHandlers handlers);

  PcapFile file_;
  uint16_t lidar_port_;
  uint16_t imu_port_;
  double rate_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  ExtractorStats stats_;
  std::atomic<uint64_t> other_ports_{0};
  std::thread thread_;
};

}  // namespace flisp::ouster
