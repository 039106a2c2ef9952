#include "core/deployment_check.h"

#include <catch2/catch.hpp>
#include <memory>
#include <stdexcept>
#include <string>

#include "core/component_registry.h"
#include "core/deployment.h"
#include "core/recording_context.h"
#include "flisp/msg/health.h"
#include "flisp/msg/imu.h"
#include "flisp/msg/path.h"
#include "flisp/msg/point_cloud.h"

using flisp::core::check_deployment;
using flisp::core::ClockMode;
using flisp::core::Component;
using flisp::core::ComponentContext;
using flisp::core::ComponentRegistry;
using flisp::core::ConfigError;
using flisp::core::DeclaredPort;
using flisp::core::Deployment;
using flisp::core::DeploymentCheckReport;
using flisp::core::MessagePtr;
using flisp::core::Output;
using flisp::core::parse_deployment;
using flisp::core::RecordingContext;
using flisp::msg::Imu;
using flisp::msg::Path;
using flisp::msg::PointCloud;

namespace {

// ---- Test components -----------------------------------------------------------

struct SourceParams {
  double rate_hz = 10.0;
  void declare(flisp::core::ParameterDeclaration& d) {
    d.field("rate_hz", rate_hz, "publish rate [Hz]").range(0.1, 1000.0);
  }
};

class CloudSource : public Component {
 public:
  explicit CloudSource(ComponentContext& context)
      : Component(context), params_(declare_parameters<SourceParams>()) {
    cloud_ = declare_output<PointCloud>("cloud");
    declare_timer("publish", 1.0 / params_.rate_hz, [this] { cloud_.publish(PointCloud()); });
  }

 private:
  SourceParams params_;
  Output<PointCloud> cloud_;
};
FLISP_REGISTER_COMPONENT("test/cloud_source", CloudSource, "publishes empty clouds")

class CloudSink : public Component {
 public:
  explicit CloudSink(ComponentContext& context) : Component(context) {
    declare_input<PointCloud>("cloud", [this](const MessagePtr<PointCloud>&) { ++received; });
  }
  int received = 0;
};
FLISP_REGISTER_COMPONENT("test/cloud_sink", CloudSink, "counts clouds")

class ImuSink : public Component {
 public:
  explicit ImuSink(ComponentContext& context) : Component(context) {
    declare_input<Imu>("imu", [](const MessagePtr<Imu>&) {});
  }
};
FLISP_REGISTER_COMPONENT("test/imu_sink", ImuSink, "reads an IMU")

class HealthWatcher : public Component {
 public:
  explicit HealthWatcher(ComponentContext& context) : Component(context) {
    declare_input<flisp::msg::ComponentHealth>(
        "health", [](const MessagePtr<flisp::msg::ComponentHealth>&) {});
  }
};
FLISP_REGISTER_COMPONENT("test/health_watcher", HealthWatcher, "reads component health")

class PathSource : public Component {
 public:
  explicit PathSource(ComponentContext& context) : Component(context) {
    path_ = declare_output<Path>("path");
  }

 private:
  Output<Path> path_;
};
FLISP_REGISTER_COMPONENT("test/path_source", PathSource, "publishes paths")

class Broken : public Component {
 public:
  explicit Broken(ComponentContext& context) : Component(context) {
    throw std::runtime_error("no device at /dev/null0");
  }
};
FLISP_REGISTER_COMPONENT("test/broken", Broken, "throws from its constructor")

class DuplicatePort : public Component {
 public:
  explicit DuplicatePort(ComponentContext& context) : Component(context) {
    first_ = declare_output<PointCloud>("cloud");
    declare_input<PointCloud>("cloud", [](const MessagePtr<PointCloud>&) {});
  }

 private:
  Output<PointCloud> first_;
};
FLISP_REGISTER_COMPONENT("test/duplicate_port", DuplicatePort, "declares one port twice")

// ---- Helpers ---------------------------------------------------------------------

/// A one-process deployment with the given components (YAML list items,
/// each line indented by 6 spaces) and extra top-level lines.
Deployment deployment(const std::string& components, const std::string& extra = "") {
  return parse_deployment(
      "name: check\ndomain_id: 3\nprocesses:\n  - name: main\n"
      "    components:\n" +
          components + extra,
      "check.yaml");
}

std::string problems_of(const DeploymentCheckReport& report) {
  std::string text;
  for (const auto& problem : report.problems) text += problem.to_string() + "\n";
  return text;
}

const std::string kSource = "      - {name: source, type: test/cloud_source}\n";
const std::string kSink = "      - {name: sink, type: test/cloud_sink}\n";

}  // namespace

// ---- RecordingContext ------------------------------------------------------------

TEST_CASE("recording context: ports carry the remapped topic, type, QoS and handler",
          "[deployment_check]") {
  const Deployment d = deployment(
      "      - name: sink\n"
      "        type: test/cloud_sink\n"
      "        remap: {cloud: lidar/points}\n"
      "        qos: {cloud: {reliability: best_effort, depth: 5, when_busy: queue, "
      "run_inline: true}}\n");
  const auto& spec = d.processes[0].components[0];
  RecordingContext context(spec, ClockMode::kSimulated);
  auto component = ComponentRegistry::find("test/cloud_sink")->factory(context);

  REQUIRE(context.ports().size() == 1);
  const DeclaredPort& port = context.ports()[0];
  CHECK(port.port == "cloud");
  CHECK(port.topic == "lidar/points");
  CHECK(port.type->idl_name == "flisp::msg::PointCloud");
  CHECK(port.is_input);
  CHECK(port.qos.reliability == flisp::core::Reliability::kBestEffort);
  CHECK(port.qos.depth == 5u);
  CHECK(port.qos.when_busy == flisp::core::WhenBusy::kQueue);
  CHECK(port.qos.durability == flisp::core::Durability::kVolatile);
  CHECK(port.qos.run_inline);
  REQUIRE(port.handler);
  port.handler(std::make_shared<const PointCloud>());
  CHECK(static_cast<CloudSink&>(*component).received == 1);
  CHECK(context.find_port("cloud") == &port);
  CHECK(context.find_port("nope") == nullptr);
  CHECK(context.clock().now() == 0);
  CHECK(context.clock().mode() == ClockMode::kSimulated);
  CHECK(context.instance_name() == "sink");
  CHECK(context.type_name() == "test/cloud_sink");
}

TEST_CASE("recording context: timers are recorded and outputs drop messages",
          "[deployment_check]") {
  const Deployment d =
      deployment("      - {name: source, type: test/cloud_source, params: {rate_hz: 4}}\n");
  RecordingContext context(d.processes[0].components[0], ClockMode::kReal);
  auto component = ComponentRegistry::find("test/cloud_source")->factory(context);
  REQUIRE(context.ports().size() == 1);
  CHECK_FALSE(context.ports()[0].is_input);
  CHECK_FALSE(context.ports()[0].handler);
  REQUIRE(context.timers().size() == 1);
  CHECK(context.timers()[0].name == "publish");
  CHECK(context.timers()[0].period_s == 0.25);
  CHECK_NOTHROW(context.timers()[0].handler());  // publishes into the dropping backend
}

TEST_CASE("recording context: duplicate names and bad periods are ConfigErrors",
          "[deployment_check]") {
  const Deployment d = deployment("      - {name: dup, type: test/duplicate_port}\n");
  const auto& spec = d.processes[0].components[0];
  RecordingContext context(spec, ClockMode::kReal);
  try {
    ComponentRegistry::find("test/duplicate_port")->factory(context);
    FAIL("no error");
  } catch (const ConfigError& e) {
    CHECK(std::string(e.what()) ==
          "check.yaml:6:9: component 'dup' (test/duplicate_port): port 'cloud' is declared "
          "twice");
  }
  RecordingContext timers(spec, ClockMode::kReal);
  timers.add_timer("t", 1.0, [] {});
  CHECK_THROWS_WITH(timers.add_timer("t", 2.0, [] {}),
                    Catch::Contains("timer 't' is declared twice"));
  CHECK_THROWS_WITH(timers.add_timer("u", 0.0, [] {}), Catch::Contains("must be > 0 and finite"));
  CHECK_THROWS_WITH(timers.add_output("bad name", flisp::core::type_info<PointCloud>(), {}),
                    Catch::Contains("port name 'bad name' is not a valid topic name"));
}

// ---- check_deployment ------------------------------------------------------------

TEST_CASE("check: a wired deployment is valid", "[deployment_check]") {
  const DeploymentCheckReport report = check_deployment(deployment(kSource + kSink));
  INFO(report.brief_report());
  CHECK(report.ok());
  CHECK(report.problems.empty());
  CHECK(report.components == 2);
  CHECK(report.topics == 1);
  CHECK(report.brief_report() ==
        "deployment 'check' (check.yaml): valid: 1 processes, 2 components, 1 topics\n");
}

TEST_CASE("check: a clock source's acknowledgement input is fed by the framework in simulated time",
          "[deployment_check]") {
  const std::string clock =
      "      - {name: clock, type: core/sim_clock, remap: {clock: flisp/clock, clock_ack: flisp/clock_ack}}\n";
  for (const char* mode : {"simulated", "lockstep"}) {
    INFO("clock mode " << mode);
    const DeploymentCheckReport report =
        check_deployment(deployment(clock, std::string("clock: {mode: ") + mode + "}\n"));
    INFO(problems_of(report));
    CHECK(report.ok());
  }
  // In real time nothing acknowledges: a clock source there is a mistake worth naming.
  const DeploymentCheckReport real = check_deployment(deployment(clock));
  CHECK_FALSE(real.ok());
  CHECK_THAT(problems_of(real), Catch::Contains("flisp/clock_ack"));
}

TEST_CASE("check: the framework's health and log topics are fed by every process",
          "[deployment_check]") {
  const DeploymentCheckReport report = check_deployment(deployment(
      "      - {name: watcher, type: test/health_watcher, remap: {health: flisp/health}}\n"));
  INFO(problems_of(report));
  CHECK(report.ok());
  // Another topic of that type is still an input nobody feeds.
  const DeploymentCheckReport unfed = check_deployment(deployment(
      "      - {name: watcher, type: test/health_watcher, remap: {health: ops/health}}\n"));
  CHECK_THAT(problems_of(unfed), Catch::Contains("ops/health"));
}

TEST_CASE("check: an unpaced clock without lock-step is refused", "[deployment_check]") {
  const DeploymentCheckReport report = check_deployment(deployment(
      "      - {name: clock, type: core/sim_clock, params: {real_time_factor: 0},"
      " remap: {clock: flisp/clock, clock_ack: flisp/clock_ack}}\n",
      "clock: {mode: simulated}\n"));
  CHECK_THAT(problems_of(report), Catch::Contains("real_time_factor 0 (as fast as possible) needs "
                                                  "lockstep_processes"));
}

TEST_CASE("check: an unregistered type lists the registered ones", "[deployment_check]") {
  const DeploymentCheckReport report =
      check_deployment(deployment("      - {name: x, type: test/nothing}\n"));
  CHECK_FALSE(report.ok());
  REQUIRE(report.problems.size() == 1);
  CHECK(report.problems[0].where.to_string() == "check.yaml:6:9");
  CHECK_THAT(report.problems[0].message,
             Catch::StartsWith("component 'x': type 'test/nothing' is not registered; "
                               "registered types: ") &&
                 Catch::Contains("test/cloud_sink, test/cloud_source"));
}

TEST_CASE("check: parameter errors are reported where they were written", "[deployment_check]") {
  const DeploymentCheckReport report =
      check_deployment(deployment("      - name: source\n"
                                  "        type: test/cloud_source\n"
                                  "        params: {rate_hz: 0, rate: 3}\n" +
                                  kSink));
  REQUIRE(report.problems.size() == 1);
  CHECK(report.problems[0].to_string() ==
        "check.yaml:8:18: component 'source' (test/cloud_source): parameter 'rate_hz' = 0: "
        "must be in [0.1, 1000]\n"
        "check.yaml:8:30: component 'source' (test/cloud_source): unknown parameter 'rate' "
        "(known: rate_hz)");
  CHECK(report.unconstructed == 1);
  CHECK_THAT(report.brief_report(), Catch::Contains("1 problem\n"));
}

TEST_CASE("check: a throwing constructor is reported at the component", "[deployment_check]") {
  const DeploymentCheckReport report =
      check_deployment(deployment("      - {name: cam, type: test/broken}\n"));
  REQUIRE(report.problems.size() == 1);
  CHECK(report.problems[0].to_string() ==
        "check.yaml:6:9: component 'cam' (test/broken): constructor failed: no device at "
        "/dev/null0");
}

TEST_CASE("check: remap and qos keys must name ports", "[deployment_check]") {
  const DeploymentCheckReport report =
      check_deployment(deployment("      - name: source\n"
                                  "        type: test/cloud_source\n"
                                  "        remap: {clod: points}\n"
                                  "        qos:\n"
                                  "          cloud: {when_busy: queue}\n"
                                  "          cluod: {depth: 2}\n" +
                                  kSink));
  INFO(problems_of(report));
  REQUIRE(report.problems.size() == 3);
  CHECK(report.problems[0].to_string() ==
        "check.yaml:6:9: component 'source' (test/cloud_source): remap key 'clod' (-> "
        "'points') is not a port; ports: cloud (output)");
  CHECK(report.problems[1].to_string() ==
        "check.yaml:10:11: component 'source' (test/cloud_source): qos.cloud.when_busy applies "
        "to inputs only; 'cloud' is an output");
  CHECK(report.problems[2].to_string() ==
        "check.yaml:11:11: component 'source' (test/cloud_source): qos key 'cluod' is not a "
        "port; ports: cloud (output)");
}

TEST_CASE("check: run_inline on an output is refused", "[deployment_check]") {
  const DeploymentCheckReport report =
      check_deployment(deployment("      - name: source\n"
                                  "        type: test/cloud_source\n"
                                  "        qos: {cloud: {run_inline: true}}\n" +
                                  kSink));
  INFO(problems_of(report));
  REQUIRE(report.problems.size() == 1);
  CHECK(report.problems[0].to_string() ==
        "check.yaml:8:15: component 'source' (test/cloud_source): qos.cloud.run_inline applies "
        "to inputs only; 'cloud' is an output");
}

TEST_CASE("check: an input needs a publisher or an external topic", "[deployment_check]") {
  const std::string imu = "      - {name: imu_reader, type: test/imu_sink}\n";
  const DeploymentCheckReport unfed = check_deployment(deployment(imu));
  REQUIRE(unfed.problems.size() == 1);
  CHECK(unfed.problems[0].to_string() ==
        "check.yaml:6:9: input 'imu' of component 'imu_reader' (test/imu_sink) reads topic 'imu' "
        "(flisp::msg::Imu) that no output of the deployment publishes; remap it to one, or list "
        "it in external_topics if it comes from outside");

  CHECK(check_deployment(deployment(imu, "external_topics: [imu]\n")).ok());

  const DeploymentCheckReport misnamed = check_deployment(
      deployment(kSource + "      - {name: sink, type: test/cloud_sink, remap: {cloud: lidar}}\n"));
  REQUIRE(misnamed.problems.size() == 1);
  CHECK_THAT(misnamed.problems[0].message,
             Catch::EndsWith("(topics of that type: 'cloud' from component 'source')"));
}

TEST_CASE("check: two outputs on one topic are reported", "[deployment_check]") {
  const DeploymentCheckReport report = check_deployment(
      deployment(kSource + "      - {name: source2, type: test/cloud_source}\n" + kSink));
  REQUIRE(report.problems.size() == 1);
  CHECK(report.problems[0].to_string() ==
        "check.yaml:7:9: topic 'cloud' is published by two outputs: output 'cloud' of component "
        "'source' (test/cloud_source) (check.yaml:6:9) and output 'cloud' of component "
        "'source2' (test/cloud_source); remap one of them");
}

TEST_CASE("check: a type mismatch names both components, ports and types", "[deployment_check]") {
  const DeploymentCheckReport report = check_deployment(deployment(
      "      - {name: planner, type: test/path_source, remap: {path: cloud}}\n" + kSink));
  REQUIRE(report.problems.size() == 1);
  const std::string& message = report.problems[0].message;
  CHECK_THAT(message, Catch::StartsWith("topic 'cloud': output 'path' of component 'planner' "
                                        "(test/path_source) publishes flisp::msg::Path#"));
  CHECK_THAT(message, Catch::Contains(" but input 'cloud' of component 'sink' (test/cloud_sink) "
                                      "expects flisp::msg::PointCloud#"));
  CHECK(report.problems[0].where.line == 7);
}

TEST_CASE("check: QoS that DDS cannot match is reported", "[deployment_check]") {
  const DeploymentCheckReport report = check_deployment(deployment(
      "      - {name: source, type: test/cloud_source, qos: {cloud: {reliability: best_effort}}}\n"
      "      - {name: sink, type: test/cloud_sink, qos: {cloud: {durability: "
      "transient_local}}}\n"));
  INFO(problems_of(report));
  REQUIRE(report.problems.size() == 2);
  CHECK_THAT(report.problems[0].message,
             Catch::Contains("input 'cloud' of component 'sink' (test/cloud_sink) is reliable but "
                             "output 'cloud' of component 'source' (test/cloud_source) is "
                             "best_effort"));
  CHECK_THAT(report.problems[1].message, Catch::Contains("is transient_local but"));
}

TEST_CASE("check: unfed inputs are not reported when a component failed", "[deployment_check]") {
  const DeploymentCheckReport report = check_deployment(deployment(
      "      - {name: source, type: test/cloud_source, params: {rate_hz: -1}}\n" + kSink));
  REQUIRE(report.problems.size() == 1);
  CHECK_THAT(report.problems[0].message, Catch::Contains("parameter 'rate_hz' = -1"));
  CHECK_THAT(report.brief_report(),
             Catch::EndsWith("(inputs without a publisher not checked: 1 component(s) could not "
                             "be constructed)\n"));
}
