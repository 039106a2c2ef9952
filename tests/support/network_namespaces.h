// Two network namespaces joined by a veth pair, as two hosts on one wireless
// bridge, for tests that run a deployment across hosts on one machine. The
// constructor removes namespaces of the same names left by an earlier run that
// crashed, creates both with loopback up, gives each end of the veth its
// address, and adds netem delay and loss where the kernel has netem; the
// destructor ends every process still inside the namespaces and removes them
// (the veth goes with them), also when the test failed. Needs root.
#pragma once

#include <string>
#include <vector>

namespace flisp::test {

struct NamespaceHost {
  std::string name;     ///< the namespace's name ("flisp-ugv")
  std::string device;   ///< its end of the veth, at most 15 characters ("flisp-ugv0")
  std::string address;  ///< IPv4 address of that end ("10.233.0.1"); the pair shares a /24
};

struct LinkShape {
  int delay_ms = 20;       ///< one way, each direction
  double loss_percent = 1.0;  ///< each direction
};

class NetworkNamespaces {
 public:
  /// Why namespaces cannot be made here ("" when they can): not root, no `ip`,
  /// or `ip netns add` refused. Tests skip on a non-empty answer.
  static std::string unavailable_reason();

  /// Throws std::runtime_error naming the command and its output when a step fails
  /// (what was made is removed again).
  NetworkNamespaces(NamespaceHost a, NamespaceHost b, LinkShape shape = {});
  ~NetworkNamespaces();
  NetworkNamespaces(const NetworkNamespaces&) = delete;
  NetworkNamespaces& operator=(const NetworkNamespaces&) = delete;

  /// True when the netem delay and loss are on the link.
  bool shaped() const { return shaped_; }
  /// What happened to the link shape: "netem delay 20 ms, loss 1 % each way" or why not.
  const std::string& shape_message() const { return shape_message_; }

  /// Cuts the link: every packet each way is dropped silently, the carrier
  /// stays up (netem loss 100 %, or a FIFO of length 0 without netem).
  void cut();
  /// The link as it was before the cut.
  void restore();

  /// `ip netns exec NAME` followed by `argv`: runs a program inside host `name`.
  std::vector<std::string> exec_in(const std::string& name, const std::vector<std::string>& argv) const;

 private:
  void remove();
  NamespaceHost a_;
  NamespaceHost b_;
  bool shaped_ = false;
  std::string delay_;  // netem's arguments: "20ms", "1%"
  std::string loss_;
  std::string shape_message_;
};

}  // namespace flisp::test
