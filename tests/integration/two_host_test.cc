// The deployment across two hosts on one machine: network namespaces ugv and
// gcs joined by a veth pair (tests/support/network_namespaces.h; netem delay
// and loss where the kernel has netem). The mission of
// config/deployments/two_host.yaml runs on ugv under `flisp launch --host ugv`,
// the ground station's monitor and a `flisp record` on gcs; a second recorder
// on ugv is the vehicle's own log. The link is cut twice (shorter and longer
// than Fast DDS's 20 s participant lease) and restored. Checked: the gcs side
// gets paths and status; during a cut the UGV keeps planning and the UAV keeps
// receiving its setpoints (the vehicle-side recording has no gap); after each
// restore the monitor sees the UGV again within 5 s, nothing restarted; the
// gcs recorder ran through the cuts and marked each as a gap. Printed: messages
// lost per cut (from header.seq) and the time to recover.
// Needs root and `ip netns`; otherwise it exits with ctest's skip code.
// DDS domain 133 inside the namespaces (their own ports; no shared memory).
#include <catch2/catch.hpp>

#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "components/recording/mcap_info.h"
#include "components/recording/mcap_source.h"
#include "core/introspection/cdr_decoder.h"
#include "core/introspection/idl_parser.h"
#include "core/json_reader.h"
#include "tests/support/child_process.h"
#include "tests/support/network_namespaces.h"

namespace flisp::test {
namespace {

using namespace std::chrono_literals;

// ctest's SKIP_RETURN_CODE for this test (tests/integration/CMakeLists.txt).
constexpr int kSkipStatus = 77;
const NamespaceHost kUgv{"flisp-ugv", "flisp-ugv0", "10.233.0.1"};
const NamespaceHost kGcs{"flisp-gcs", "flisp-gcs0", "10.233.0.2"};
// The first is longer than the monitor's link timeout (3 s) plus a health period, so
// the page shows the link lost; the second longer than Fast DDS's 20 s participant
// lease, so the hosts drop each other's participants and must discover them again.
const std::vector<std::chrono::seconds> kCuts{8s, 25s};
constexpr double kMaxRecoveryS = 5.0;
// Regular topics the gcs recorder records, and the vehicle's own.
const std::vector<std::string> kGcsTopics{"ugv/status", "ugv/path", "uav/status", "uav/path",
                                          "sim/ugv/ground_truth"};
const std::vector<std::string> kUgvTopics{"ugv/status", "uav/setpoint", "uav/status"};

int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

double seconds(int64_t ns) { return static_cast<double>(ns) * 1e-9; }

struct Sample {
  int64_t log_ns;
  uint64_t seq;
  std::string state;  // PlannerStatus.state, "" for other types
};

// Every message of each topic of a recording, decoded through the IDL the file holds.
std::map<std::string, std::vector<Sample>> read_samples(const std::string& path) {
  auto source = recording::open_mcap_source(path);
  std::vector<introspection::TypeTable> types;
  std::vector<std::string> type_names;
  for (const auto& topic : source->topics()) {
    types.push_back(introspection::parse_idl(topic.idl_text, topic.topic));
    type_names.push_back(topic.dds_type_name.substr(0, topic.dds_type_name.find('#')));
  }
  std::map<std::string, std::vector<Sample>> samples;
  recording::RecordedMessage m;
  while (source->next(m)) {
    const auto value = introspection::decode_cdr(types[m.topic_index], type_names[m.topic_index], m.data.data(),
                                                 m.data.size());
    const auto* state = value.find("state");
    samples[source->topics()[m.topic_index].topic].push_back(
        {m.log_time_ns, value.find("header.seq")->as_uint(), state ? state->enum_name() : ""});
  }
  return samples;
}

std::vector<std::map<std::string, std::string>> gap_records(const std::string& path) {
  std::vector<std::map<std::string, std::string>> gaps;
  for (const auto& [name, entries] : recording::read_mcap_info(path, false).metadata) {
    if (name == "flisp.gap") gaps.push_back(entries);
  }
  return gaps;
}

std::size_t count_between(const std::vector<Sample>& samples, int64_t from_ns, int64_t to_ns) {
  return static_cast<std::size_t>(std::count_if(samples.begin(), samples.end(), [&](const Sample& s) {
    return s.log_ns >= from_ns && s.log_ns < to_ns;
  }));
}

// Messages of one writer never received: sequence numbers missing from the
// last one received before `from_ns` to the last one received before `to_ns`.
uint64_t lost_between(const std::vector<Sample>& samples, int64_t from_ns, int64_t to_ns) {
  uint64_t first = 0, last = 0;
  bool have_first = false;
  for (const Sample& s : samples) {
    if (s.log_ns < from_ns) {
      first = std::max(first, s.seq);
      have_first = true;
    }
    if (s.log_ns < to_ns) last = std::max(last, s.seq);
  }
  if (!have_first || last <= first) return 0;
  std::vector<uint64_t> seen;
  for (const Sample& s : samples) {
    if (s.seq > first && s.seq <= last) seen.push_back(s.seq);
  }
  std::sort(seen.begin(), seen.end());
  const auto received = static_cast<uint64_t>(std::unique(seen.begin(), seen.end()) - seen.begin());
  return (last - first) - received;
}

struct Cut {
  std::chrono::seconds length;
  int64_t cut_ns = 0;
  int64_t restore_ns = 0;
  double monitor_lost_after_s = -1;  // the monitor showed the UGV's link lost
  double monitor_recovery_s = -1;    // ... and up again after the restore
};

// The monitor page's view, through curl inside the gcs namespace.
class StationView {
 public:
  explicit StationView(const NetworkNamespaces& net) : net_(net) {}
  /// GET /api/state, parsed; an empty object when the page does not answer.
  core::JsonNode state() const {
    ChildProcess curl(net_.exec_in(kGcs.name, {"/usr/bin/curl", "-s", "-m", "1", "http://127.0.0.1:8765/api/state"}));
    if (curl.wait_exit(5s) != 0) return {};
    try {
      return core::parse_json(curl.output());
    } catch (const std::runtime_error&) {
      return {};
    }
  }
  /// Whether the page shows the UGV's link up.
  bool ugv_link_up() const {
    const core::JsonNode s = state();
    const auto links = s.members.find("links");
    if (links == s.members.end()) return false;
    for (const core::JsonNode& link : links->second.elements) {
      if (link.at("host").text == "ugv") return link.at("up").boolean;
    }
    return false;
  }
  /// Whether it has a UGV path and a planner status.
  bool has_path_and_status() const {
    const core::JsonNode s = state();
    if (!s.members.count("ugv") || !s.members.count("planner")) return false;
    return s.at("planner").kind == core::JsonNode::Kind::kObject && !s.at("ugv.path").elements.empty();
  }

 private:
  const NetworkNamespaces& net_;
};

// Like wait_until, at the page's own 5 Hz: each look is a curl inside the
// namespace, and the two cores also run the mission. The times measured with
// it are good to this period.
constexpr auto kPollPeriod = 200ms;
bool poll_until(const std::function<bool()>& condition, std::chrono::nanoseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    const auto next = std::chrono::steady_clock::now() + kPollPeriod;
    if (condition()) return true;
    if (next > deadline) return false;
    std::this_thread::sleep_until(next);
  }
}

void stop(ChildProcess& child, const std::string& what) {
  child.send_signal(SIGTERM);
  const int status = child.wait_exit(30s);
  INFO(what << " printed:\n" << child.output());
  CHECK(status == 0);
}

}  // namespace

TEST_CASE("two hosts: the ground station follows the mission across link cuts", "[integration][network]") {
  const std::string unavailable = NetworkNamespaces::unavailable_reason();
  if (!unavailable.empty()) {
    std::cout << "SKIPPED: " << unavailable << std::endl;
    std::exit(kSkipStatus);  // nothing made yet; ctest shows the test as skipped
  }
  NetworkNamespaces net(kUgv, kGcs);
  std::cout << "link: " << net.shape_message() << std::endl;

  const std::string dir = make_temp_dir("flisp-two-host");
  const std::string deployment = source_path("config/deployments/two_host.yaml");
  const std::vector<std::string> arguments{"--world", source_path("config/worlds/straight.yaml"), "--columns", "512",
                                           "--speed", "0.8", "--summary", dir + "/summary.json"};
  const std::string flisp = flisp_program();
  // `host` is the deployment's name of the host the namespace stands for.
  auto launch = [&](const NamespaceHost& ns, const std::string& host) {
    std::vector<std::string> argv{flisp, "launch", deployment, "--host", host, "--no-restart"};
    argv.insert(argv.end(), arguments.begin(), arguments.end());
    return net.exec_in(ns.name, argv);
  };
  auto recorder = [&](const NamespaceHost& host, const std::vector<std::string>& topics, const std::string& file) {
    std::vector<std::string> argv{flisp, "record"};
    argv.insert(argv.end(), topics.begin(), topics.end());
    // A gap is 2 s of silence at least: a loaded machine's hiccups are none.
    const std::vector<std::string> options{"--deployment", deployment, "-o",          file,
                                           "--chunk-duration", "0.5",  "--min-gap", "2"};
    argv.insert(argv.end(), options.begin(), options.end());
    return net.exec_in(host.name, argv);
  };
  const std::string gcs_file = dir + "/gcs.mcap";
  const std::string ugv_file = dir + "/ugv.mcap";

  ChildProcess ugv(launch(kUgv, "ugv"));
  ChildProcess gcs(launch(kGcs, "gcs"));
  ChildProcess gcs_recorder(recorder(kGcs, kGcsTopics, gcs_file));
  ChildProcess ugv_recorder(recorder(kUgv, kUgvTopics, ugv_file));
  const StationView station(net);

  // The station gets paths and status from across the link.
  if (!poll_until([&] { return station.ugv_link_up() && station.has_path_and_status(); }, 120s)) {
    FAIL("the ground station never showed the UGV's path and status\nugv:\n"
         << ugv.output() << "\ngcs:\n" << gcs.output() << "\ngcs recorder:\n" << gcs_recorder.output());
  }
  std::this_thread::sleep_for(5s);  // a stretch of normal traffic before the first cut

  std::vector<Cut> cuts;
  for (const auto length : kCuts) {
    Cut cut{length};
    cut.cut_ns = now_ns();
    net.cut();
    const bool lost = poll_until([&] { return !station.ugv_link_up(); }, length);
    if (lost) cut.monitor_lost_after_s = seconds(now_ns() - cut.cut_ns);
    std::this_thread::sleep_for(std::chrono::nanoseconds(cut.cut_ns + std::chrono::nanoseconds(length).count() - now_ns()));
    cut.restore_ns = now_ns();
    net.restore();
    const bool back = poll_until([&] { return station.ugv_link_up(); }, 20s);
    if (back) cut.monitor_recovery_s = seconds(now_ns() - cut.restore_ns);
    CHECK(lost);
    CHECK(back);
    cuts.push_back(cut);
    std::this_thread::sleep_for(8s);  // traffic after the restore, before the next cut
  }
  REQUIRE(station.has_path_and_status());

  stop(gcs_recorder, "the gcs recorder");
  stop(ugv_recorder, "the ugv recorder");
  stop(gcs, "gcs's flisp launch");
  stop(ugv, "ugv's flisp launch");
  // Nothing was restarted, on either host (launch runs with --no-restart: a
  // process that died would have ended it with status 1).
  CHECK(ugv.output().find("restarting") == std::string::npos);
  CHECK(gcs.output().find("restarting") == std::string::npos);
  CHECK(gcs_recorder.output().find("flisp record: gap in 'ugv/status'") != std::string::npos);

  const auto gcs_samples = read_samples(gcs_file);
  const auto ugv_samples = read_samples(ugv_file);
  const auto gcs_gaps = gap_records(gcs_file);
  const auto ugv_gaps = gap_records(ugv_file);
  for (const std::string& topic : kGcsTopics) REQUIRE(gcs_samples.count(topic));
  for (const std::string& topic : kUgvTopics) REQUIRE(ugv_samples.count(topic));

  for (std::size_t k = 0; k < cuts.size(); ++k) {
    const Cut& cut = cuts[k];
    const int64_t next = k + 1 < cuts.size() ? cuts[k + 1].cut_ns : INT64_MAX;
    const double length_s = static_cast<double>(cut.length.count());
    std::printf("FIGURE cut %zu (%.0f s): monitor showed the link lost after %.2f s, up again %.2f s after the restore\n",
                k + 1, length_s, cut.monitor_lost_after_s, cut.monitor_recovery_s);
    CHECK(cut.monitor_recovery_s >= 0.0);
    CHECK(cut.monitor_recovery_s <= kMaxRecoveryS);

    // gcs: each topic stopped, came back within 5 s, and its gap is marked.
    for (const std::string& topic : kGcsTopics) {
      const auto& samples = gcs_samples.at(topic);
      INFO("gcs topic " << topic << ", cut " << k + 1);
      const auto first_after = std::find_if(samples.begin(), samples.end(),
                                            [&](const Sample& s) { return s.log_ns >= cut.restore_ns; });
      REQUIRE(first_after != samples.end());
      const double recovery_s = seconds(first_after->log_ns - cut.restore_ns);
      const uint64_t lost = lost_between(samples, cut.cut_ns, next);
      const double rate = static_cast<double>(count_between(samples, cut.cut_ns - 5'000'000'000, cut.cut_ns)) / 5.0;
      std::printf("FIGURE cut %zu (%.0f s) %-22s lost %4llu messages (%.1f Hz before: %.0f in the cut), first after the restore in %.2f s\n",
                  k + 1, length_s, topic.c_str(), static_cast<unsigned long long>(lost), rate, rate * length_s,
                  recovery_s);
      CHECK(recovery_s <= kMaxRecoveryS);
      CHECK(lost > 0);  // the cut did cut: samples published during it are missing
      // Nothing arrived during the cut (well inside it: the last samples in flight, the first repaired).
      CHECK(count_between(samples, cut.cut_ns + 1'000'000'000, cut.restore_ns) == 0);
      const bool marked = std::any_of(gcs_gaps.begin(), gcs_gaps.end(), [&](const auto& gap) {
        const int64_t before = std::stoll(gap.at("last_before_ns"));
        const int64_t after = std::stoll(gap.at("first_after_ns"));
        return gap.at("topic") == topic && gap.at("resumed") == "true" && before <= cut.cut_ns + 1'000'000'000 &&
               before >= cut.cut_ns - 2'000'000'000 && after >= cut.restore_ns &&
               after <= cut.restore_ns + static_cast<int64_t>(kMaxRecoveryS * 1e9);
      });
      CHECK(marked);
    }

    // ugv: the planner kept planning and the UAV kept getting setpoints, at their usual rate.
    for (const std::string& topic : kUgvTopics) {
      const auto& samples = ugv_samples.at(topic);
      const double before = static_cast<double>(count_between(samples, cut.cut_ns - 5'000'000'000, cut.cut_ns)) / 5.0;
      const double during =
          static_cast<double>(count_between(samples, cut.cut_ns, cut.restore_ns)) / seconds(cut.restore_ns - cut.cut_ns);
      std::printf("FIGURE cut %zu (%.0f s) ugv side %-14s %.1f Hz during the cut (%.1f Hz before)\n", k + 1, length_s,
                  topic.c_str(), during, before);
      INFO("ugv topic " << topic << ", cut " << k + 1);
      CHECK(before > 0.0);
      CHECK(during >= 0.7 * before);
    }
    std::map<std::string, int> states;
    for (const Sample& s : ugv_samples.at("ugv/status")) {
      if (s.log_ns >= cut.cut_ns && s.log_ns < cut.restore_ns) ++states[s.state];
    }
    std::string summary;
    for (const auto& [state, count] : states) summary += " " + state + " " + std::to_string(count);
    std::printf("FIGURE cut %zu (%.0f s) ugv planner states during the cut:%s\n", k + 1, length_s, summary.c_str());
    CHECK(states["PLANNER_OK"] > 0);
    CHECK(states["PLANNER_STALE_INPUT"] == 0);
  }
  // The vehicle's own recording is whole: no topic went silent on its side.
  std::string ugv_side_gaps;
  for (const auto& gap : ugv_gaps) ugv_side_gaps += " " + gap.at("topic") + " (" + gap.at("silence_s") + " s)";
  INFO("gaps in the ugv-side recording:" << ugv_side_gaps);
  CHECK(ugv_gaps.empty());
  std::fflush(stdout);
  std::filesystem::remove_all(dir);
}

}  // namespace flisp::test
