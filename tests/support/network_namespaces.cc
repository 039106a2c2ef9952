#include "tests/support/network_namespaces.h"

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "tests/support/child_process.h"

namespace flisp::test {

namespace {

using namespace std::chrono_literals;

// `ip` from the usual places: ChildProcess execs a path, not a name.
std::string ip_program() {
  for (const char* dir : {"/usr/sbin", "/sbin", "/usr/bin", "/bin"}) {
    const std::string path = std::string(dir) + "/ip";
    if (::access(path.c_str(), X_OK) == 0) return path;
  }
  return "";
}

struct Result {
  int status;
  std::string output;
};

Result run(const std::vector<std::string>& args) {
  std::vector<std::string> argv{ip_program()};
  argv.insert(argv.end(), args.begin(), args.end());
  ChildProcess child(argv);
  const int status = child.wait_exit(30s);
  std::string output = child.output();
  while (!output.empty() && (output.back() == '\n' || output.back() == ' ')) output.pop_back();
  return {status, output};
}

std::string joined(const std::vector<std::string>& args) {
  std::string text = "ip";
  for (const std::string& arg : args) text += " " + arg;
  return text;
}

void run_or_throw(const std::vector<std::string>& args) {
  const Result result = run(args);
  if (result.status != 0) {
    throw std::runtime_error("'" + joined(args) + "' failed (status " + std::to_string(result.status) +
                             "): " + result.output);
  }
}

// `ip netns exec NAME tc ARGS...`: tc inside a namespace.
std::vector<std::string> tc(const std::string& name, const std::vector<std::string>& args) {
  std::vector<std::string> full{"netns", "exec", name, "tc"};
  full.insert(full.end(), args.begin(), args.end());
  return full;
}

bool namespace_exists(const std::string& name) {
  return std::filesystem::exists("/var/run/netns/" + name) || std::filesystem::exists("/run/netns/" + name);
}

std::vector<pid_t> pids_in(const std::string& name) {
  std::vector<pid_t> pids;
  std::istringstream lines(run({"netns", "pids", name}).output);
  long pid = 0;
  while (lines >> pid) pids.push_back(static_cast<pid_t>(pid));
  return pids;
}

// SIGTERM, a few seconds to exit, then SIGKILL: the processes a test started
// in the namespace and did not stop (a crashed test's, or this one's after a failure).
void end_processes_in(const std::string& name) {
  for (pid_t pid : pids_in(name)) ::kill(pid, SIGTERM);
  wait_until([&] { return pids_in(name).empty(); }, 5s);
  for (pid_t pid : pids_in(name)) ::kill(pid, SIGKILL);
  wait_until([&] { return pids_in(name).empty(); }, 5s);
}

void remove_namespace(const std::string& name) {
  if (!namespace_exists(name)) return;
  end_processes_in(name);
  run({"netns", "delete", name});
}

}  // namespace

std::string NetworkNamespaces::unavailable_reason() {
  if (::geteuid() != 0) return "network namespaces need root (run the test as root, or with sudo)";
  if (ip_program().empty()) return "no 'ip' program (Debian package iproute2)";
  const std::string probe = "flisp-probe-" + std::to_string(::getpid());
  const Result added = run({"netns", "add", probe});
  if (added.status != 0) return "'ip netns add' does not work here: " + added.output;
  run({"netns", "delete", probe});
  return "";
}

NetworkNamespaces::NetworkNamespaces(NamespaceHost a, NamespaceHost b, LinkShape shape)
    : a_(std::move(a)), b_(std::move(b)) {
  remove();  // left by an earlier run that crashed
  try {
    run_or_throw({"netns", "add", a_.name});
    run_or_throw({"netns", "add", b_.name});
    run_or_throw({"link", "add", a_.device, "netns", a_.name, "type", "veth", "peer", "name", b_.device, "netns",
                  b_.name});
    for (const NamespaceHost* host : {&a_, &b_}) {
      run_or_throw({"-n", host->name, "link", "set", "lo", "up"});
      run_or_throw({"-n", host->name, "addr", "add", host->address + "/24", "dev", host->device});
      run_or_throw({"-n", host->name, "link", "set", host->device, "up"});
    }
    // netem on each end's egress: the delay and loss of each direction.
    char loss[32];
    std::snprintf(loss, sizeof loss, "%g%%", shape.loss_percent);
    loss_ = loss;
    delay_ = std::to_string(shape.delay_ms) + "ms";
    shaped_ = true;
    for (const NamespaceHost* host : {&a_, &b_}) {
      const Result netem = run(tc(host->name, {"qdisc", "add", "dev", host->device, "root", "netem", "delay", delay_,
                                               "loss", loss_}));
      if (netem.status != 0) {
        shaped_ = false;
        shape_message_ = "no netem delay and loss on the link (this kernel or tc has no netem: " + netem.output +
                         "); the link is an ideal veth, cut by a FIFO of length 0";
        break;
      }
    }
    if (shaped_) {
      shape_message_ = "netem delay " + std::to_string(shape.delay_ms) + " ms, loss " + loss_ + " each way";
    }
  } catch (...) {
    remove();
    throw;
  }
}

NetworkNamespaces::~NetworkNamespaces() { remove(); }

void NetworkNamespaces::remove() {
  remove_namespace(a_.name);
  remove_namespace(b_.name);
}

// The carrier stays up and packets vanish without an error, as on a bridge out
// of range (a link set down would instead fail every send with "network
// unreachable"). Without netem, a FIFO of length 0 drops every packet.
void NetworkNamespaces::cut() {
  for (const NamespaceHost* host : {&a_, &b_}) {
    if (shaped_) {
      run_or_throw(tc(host->name, {"qdisc", "change", "dev", host->device, "root", "netem", "delay", delay_, "loss", "100%"}));
    } else {
      run_or_throw(tc(host->name, {"qdisc", "replace", "dev", host->device, "root", "pfifo", "limit", "0"}));
    }
  }
}

void NetworkNamespaces::restore() {
  for (const NamespaceHost* host : {&a_, &b_}) {
    if (shaped_) {
      run_or_throw(tc(host->name, {"qdisc", "change", "dev", host->device, "root", "netem", "delay", delay_, "loss", loss_}));
    } else {
      run_or_throw(tc(host->name, {"qdisc", "del", "dev", host->device, "root"}));
    }
  }
}

std::vector<std::string> NetworkNamespaces::exec_in(const std::string& name, const std::vector<std::string>& argv) const {
  std::vector<std::string> full{ip_program(), "netns", "exec", name};
  full.insert(full.end(), argv.begin(), argv.end());
  return full;
}

}  // namespace flisp::test
