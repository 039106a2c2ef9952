// tcpdump writing what it captures on loopback into a pcap file, started and
// stopped by pid, for tests that check what went over the wire.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <string>

namespace flisp::test {

class TcpdumpCapture {
 public:
  /// Starts `tcpdump -i lo -w path FILTER` (a BPF filter, e.g. "udp dst port 7502").
  TcpdumpCapture(const std::string& path, const std::string& filter);
  ~TcpdumpCapture();
  TcpdumpCapture(const TcpdumpCapture&) = delete;
  TcpdumpCapture& operator=(const TcpdumpCapture&) = delete;

  /// Whether tcpdump said it is capturing, within `timeout`.
  bool wait_listening(std::chrono::seconds timeout) const;
  /// Stops the capture; tcpdump's exit status (0 when it wrote its file).
  int stop();
  /// What tcpdump printed (its errors, when it did not start).
  std::string log() const;

 private:
  std::string log_;
  pid_t pid_ = -1;
};

}  // namespace flisp::test
