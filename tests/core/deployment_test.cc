#include "core/deployment.h"

#include <catch2/catch.hpp>
#include <string>

using flisp::core::ClockMode;
using flisp::core::ConfigError;
using flisp::core::Deployment;
using flisp::core::Durability;
using flisp::core::load_deployment;
using flisp::core::parse_deployment;
using flisp::core::QoS;
using flisp::core::Reliability;
using flisp::core::WhenBusy;

namespace {

const char* const kFull = R"(name: demo
domain_id: 17
clock:
  mode: simulated
  topic: sim/clock
transport:
  shared_memory: false
  shm_segment_mib: 32
  udp: true
  udp_buffer_mib: 8
  interfaces: [127.0.0.1]
  peers: [10.0.0.2, 10.0.0.3]
  multicast_discovery: false
hosts:
  - name: ugv
    address: 127.0.0.1
  - name: uav
    address: 10.0.0.2
processes:
  - name: producer
    host: ugv
    components:
      - name: source
        type: demo/cloud_source
        params: {rate_hz: 10}
        remap: {cloud: demo/points}
        qos:
          cloud: {reliability: best_effort, durability: transient_local, depth: 4, when_busy: queue}
  - name: consumer-1
    host: uav
    ends_launch: true
    components:
      - name: counter
        type: demo/cloud_counter
external_topics: [sensors/imu]
)";

const char* const kMinimal = R"(name: demo
domain_id: 0
processes:
  - name: p
    components:
      - name: c
        type: demo/cloud_source
)";

/// The what() of the ConfigError parsing `yaml` throws, or "" if none.
std::string error_of(const std::string& yaml) {
  try {
    parse_deployment(yaml, "demo.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

/// kMinimal with `line` appended to the component (indented to match).
std::string with_component_line(const std::string& line) {
  return std::string(kMinimal) + "        " + line + "\n";
}

}  // namespace

TEST_CASE("deployment: every key of the schema is read", "[deployment]") {
  const Deployment d = parse_deployment(kFull, "demo.yaml");
  CHECK(d.file == "demo.yaml");
  CHECK(d.name == "demo");
  CHECK(d.domain_id == 17u);
  CHECK(d.clock.mode == ClockMode::kSimulated);
  CHECK(d.clock.topic == "sim/clock");
  CHECK_FALSE(d.transport.shared_memory);
  CHECK(d.transport.shm_segment_bytes == 32u << 20);
  CHECK(d.transport.udp);
  CHECK(d.transport.udp_buffer_bytes == 8u << 20);
  CHECK(d.transport.interfaces == std::vector<std::string>{"127.0.0.1"});
  CHECK(d.transport.peers == std::vector<std::string>{"10.0.0.2", "10.0.0.3"});
  CHECK_FALSE(d.transport.multicast_discovery);
  REQUIRE(d.hosts.size() == 2);
  CHECK(d.find_host("uav")->address == "10.0.0.2");
  CHECK(d.find_host("uav")->where.line == 17);
  CHECK(d.find_host("nowhere") == nullptr);
  REQUIRE(d.processes.size() == 2);
  const auto* producer = d.find_process("producer");
  REQUIRE(producer != nullptr);
  CHECK(producer->host == "ugv");
  REQUIRE(producer->components.size() == 1);
  const auto& source = producer->components[0];
  CHECK(source.name == "source");
  CHECK(source.type == "demo/cloud_source");
  CHECK(source.where.to_string() == "demo.yaml:23:9");
  CHECK(*source.parameters.scalar("rate_hz") == "10");
  CHECK(source.parameters.location("rate_hz").to_string() == "demo.yaml:25:18");
  CHECK(source.topic_of("cloud") == "demo/points");
  CHECK(source.topic_of("other") == "other");
  const auto& qos = source.qos.at("cloud");
  CHECK(*qos.reliability == Reliability::kBestEffort);
  CHECK(*qos.durability == Durability::kTransientLocal);
  CHECK(*qos.depth == 4u);
  CHECK(*qos.when_busy == WhenBusy::kQueue);
  CHECK(qos.where.line == 28);
  CHECK(d.find_process("consumer-1")->components[0].name == "counter");
  CHECK(d.find_process("consumer-1")->ends_launch);
  CHECK_FALSE(producer->ends_launch);
  CHECK(d.external_topics == std::vector<std::string>{"sensors/imu"});
}

TEST_CASE("deployment: defaults", "[deployment]") {
  const Deployment d = parse_deployment(kMinimal, "demo.yaml");
  CHECK(d.clock.mode == ClockMode::kReal);
  CHECK(d.clock.topic == "flisp/clock");
  CHECK(d.transport.shared_memory);
  CHECK(d.transport.shm_segment_bytes == 16u << 20);
  CHECK(d.transport.udp_buffer_bytes == 4u << 20);
  CHECK(d.transport.interfaces.empty());
  REQUIRE(d.hosts.size() == 1);
  CHECK(d.hosts[0].name == "localhost");
  CHECK(d.hosts[0].address == "127.0.0.1");
  CHECK(d.processes[0].host == "localhost");
  CHECK_FALSE(d.processes[0].ends_launch);
  CHECK(d.processes[0].components[0].parameters.keys().empty());
  CHECK(d.external_topics.empty());
}

TEST_CASE("deployment: security is off by default; its dir is relative to the file",
          "[deployment]") {
  CHECK_FALSE(parse_deployment(kMinimal, "demo.yaml").transport.security.enabled);
  const std::string secured = std::string(kMinimal) + "security: {enabled: true, dir: keys}\n";
  const Deployment d = parse_deployment(secured, "/etc/flisp/mission.yaml");
  CHECK(d.transport.security.enabled);
  CHECK(d.transport.security.dir == "/etc/flisp/keys");
  CHECK(d.transport.security.identity.empty());  // a process sets its host's
  const Deployment absolute =
      parse_deployment(std::string(kMinimal) + "security: {enabled: false, dir: /srv/keys/}\n", "m.yaml");
  CHECK_FALSE(absolute.transport.security.enabled);
  CHECK(absolute.transport.security.dir == "/srv/keys/");
  CHECK_THAT(error_of(std::string(kMinimal) + "security: {enabled: true}\n"),
             Catch::Contains("dir"));
  CHECK_THAT(error_of(std::string(kMinimal) + "security: {enabled: yes, dir: k}\n"),
             Catch::Contains("enabled"));
  CHECK_THAT(error_of(std::string(kMinimal) + "security: {enabled: true, dir: k, ca: x}\n"),
             Catch::Contains("ca"));
}

TEST_CASE("deployment: an optional key without a value is empty", "[deployment]") {
  const Deployment d = parse_deployment(std::string(kMinimal) +
                                            "        params:\n        remap:\n        qos:\n"
                                            "transport:\nclock:\nexternal_topics:\n",
                                        "demo.yaml");
  CHECK(d.transport.udp);
  CHECK(d.clock.mode == ClockMode::kReal);
  CHECK(d.processes[0].components[0].remap.empty());
  CHECK(d.external_topics.empty());
  CHECK_THAT(error_of("name: d\ndomain_id: 1\nprocesses:\n  - name: p\n    components:\n      -\n"),
             Catch::Contains("processes[0].components[0]: missing required key 'name'"));
}

TEST_CASE("deployment: QoS overrides set only what they name", "[deployment]") {
  flisp::core::QoSOverride override_depth;
  override_depth.depth = 8;
  QoS declared;
  declared.reliability = Reliability::kBestEffort;
  const QoS effective = override_depth.apply_to(declared);
  CHECK(effective.depth == 8u);
  CHECK(effective.reliability == Reliability::kBestEffort);
  CHECK(effective.durability == Durability::kVolatile);
  CHECK(flisp::core::to_string(effective) ==
        "reliability=best_effort durability=volatile depth=8 when_busy=keep_latest");
}

TEST_CASE("deployment: run_inline is read as a boolean and shown by to_string", "[deployment]") {
  const Deployment d =
      parse_deployment(with_component_line("qos: {cloud: {run_inline: true}}"), "demo.yaml");
  const auto& qos = d.processes[0].components[0].qos.at("cloud");
  REQUIRE(qos.run_inline.has_value());
  CHECK(*qos.run_inline);
  const QoS effective = qos.apply_to(QoS{});
  CHECK(effective.run_inline);
  CHECK(flisp::core::to_string(effective) ==
        "reliability=reliable durability=volatile depth=1 when_busy=keep_latest run_inline");
  CHECK_THAT(error_of(with_component_line("qos: {cloud: {run_inline: often}}")),
             Catch::Contains("qos.cloud.run_inline"));
}

TEST_CASE("deployment: a bad QoS value names the path, the value and the choices", "[deployment]") {
  CHECK(error_of(with_component_line("qos: {cloud: {reliability: fast}}")) ==
        "demo.yaml:8:36: processes[0].components[0].qos.cloud.reliability: 'fast' is not one "
        "of {reliable, best_effort}");
  CHECK_THAT(error_of(with_component_line("qos: {cloud: {durability: forever}}")),
             Catch::Contains("'forever' is not one of {volatile, transient_local}"));
  CHECK_THAT(error_of(with_component_line("qos: {cloud: {when_busy: drop}}")),
             Catch::Contains("'drop' is not one of {keep_latest, queue}"));
  CHECK_THAT(error_of(with_component_line("qos: {cloud: {depth: 0}}")),
             Catch::Contains("qos.cloud.depth: '0' is not an integer in [1, 10000]"));
  CHECK_THAT(error_of(with_component_line("qos: {cloud: {history: 3}}")),
             Catch::Contains("qos.cloud: unknown key 'history'; allowed keys: reliability, "
                             "durability, depth, when_busy"));
}

TEST_CASE("deployment: unknown keys are rejected everywhere with the allowed keys",
          "[deployment]") {
  CHECK(error_of(std::string(kMinimal) + "extra: 1\n") ==
        "demo.yaml:8:1: unknown key 'extra'; allowed keys: name, domain_id, arguments, clock, transport, security, "
        "hosts, processes, external_topics");
  CHECK(error_of(with_component_line("parms: {}")) ==
        "demo.yaml:8:9: processes[0].components[0]: unknown key 'parms'; allowed keys: name, "
        "type, params, remap, qos");
  CHECK_THAT(error_of(std::string(kMinimal) + "transport: {udpp: true}\n"),
             Catch::Contains("demo.yaml:8:13: transport: unknown key 'udpp'; allowed keys: "
                             "shared_memory, shm_segment_mib, udp, udp_buffer_mib, interfaces, "
                             "peers, multicast_discovery"));
  CHECK_THAT(error_of(std::string(kMinimal) + "clock: {rate: 1}\n"),
             Catch::Contains("clock: unknown key 'rate'; allowed keys: mode, topic"));
  CHECK_THAT(error_of(std::string(kMinimal) + "hosts: [{name: a, address: 1.2.3.4, ip: x}]\n"),
             Catch::Contains("hosts[0]: unknown key 'ip'; allowed keys: name, address"));
}

TEST_CASE("deployment: required keys", "[deployment]") {
  CHECK(error_of("domain_id: 1\nprocesses: []\n") == "demo.yaml:1:1: missing required key 'name'");
  CHECK_THAT(error_of("name: ''\ndomain_id: 1\n"), Catch::Contains("name: must not be empty"));
  CHECK_THAT(error_of("name: d\nprocesses: []\n"),
             Catch::Contains("missing required key 'domain_id'"));
  CHECK_THAT(error_of("name: d\ndomain_id: 1\nprocesses: []\n"),
             Catch::Contains("demo.yaml:3:12: processes: must list at least one process"));
  CHECK_THAT(error_of("name: d\ndomain_id: 1\nprocesses: [{name: p, components: []}]\n"),
             Catch::Contains("processes[0].components: must list at least one component"));
  CHECK_THAT(error_of("name: d\ndomain_id: 1\nprocesses: [{name: p, components: [{name: c}]}]\n"),
             Catch::Contains("processes[0].components[0]: missing required key 'type'"));
  CHECK_THAT(error_of(""), Catch::Contains("missing required key 'name'"));
}

TEST_CASE("deployment: domain ids stay within Fast DDS' port range", "[deployment]") {
  const std::string head = "name: d\ndomain_id: ";
  const std::string tail = "\nprocesses: [{name: p, components: [{name: c, type: t}]}]\n";
  CHECK_NOTHROW(parse_deployment(head + "232" + tail, "d.yaml"));
  CHECK(error_of(head + "233" + tail) ==
        "demo.yaml:2:12: domain_id: '233' is not an integer in [0, 232]");
  CHECK_THAT(error_of(head + "-1" + tail), Catch::Contains("'-1' is not an integer in [0, 232]"));
  CHECK_THAT(error_of(head + "seven" + tail), Catch::Contains("'seven' is not an integer"));
  CHECK_THAT(error_of(head + "[1]" + tail),
             Catch::Contains("domain_id: expected an integer in [0, 232], got a list"));
}

TEST_CASE("deployment: transport values are checked", "[deployment]") {
  const std::string base = kMinimal;
  CHECK_THAT(error_of(base + "transport: {shm_segment_mib: 0}\n"),
             Catch::Contains("transport.shm_segment_mib: '0' is not an integer in [1, 1024]"));
  CHECK_THAT(error_of(base + "transport: {udp_buffer_mib: 65}\n"),
             Catch::Contains("transport.udp_buffer_mib: '65' is not an integer in [1, 64]"));
  CHECK_THAT(error_of(base + "transport: {udp: yes}\n"),
             Catch::Contains("transport.udp: 'yes' is not one of {true, false}"));
  CHECK_THAT(error_of(base + "transport: {peers: [10.0.0.300]}\n"),
             Catch::Contains("transport.peers[0]: '10.0.0.300' is not an IPv4 address"));
  CHECK_THAT(error_of(base + "transport: {interfaces: [lo]}\n"),
             Catch::Contains("transport.interfaces[0]: 'lo' is not an IPv4 address"));
  CHECK_THAT(error_of(base + "transport: {peers: 10.0.0.2}\n"),
             Catch::Contains("transport.peers: '10.0.0.2' is not a list"));
  CHECK_THAT(error_of(base + "clock: {mode: fast}\n"),
             Catch::Contains("clock.mode: 'fast' is not one of {real, simulated, lockstep}"));
}

TEST_CASE("deployment: names and topics are checked", "[deployment]") {
  CHECK_THAT(error_of(with_component_line("remap: {cloud: demo//points}")),
             Catch::Contains("processes[0].components[0].remap.cloud: 'demo//points' is not a "
                             "valid topic name"));
  CHECK_THAT(error_of(with_component_line("remap: {cloud: /points}")),
             Catch::Contains("'/points' is not a valid topic name"));
  CHECK_THAT(error_of(std::string(kMinimal) + "external_topics: [imu/]\n"),
             Catch::Contains("external_topics[0]: 'imu/' is not a valid topic name"));
  CHECK_THAT(error_of(std::string(kMinimal) + "external_topics: [imu, imu]\n"),
             Catch::Contains("external_topics[1]: topic 'imu' is already used by "
                             "external_topics[0]"));
  CHECK_THAT(error_of("name: d\ndomain_id: 1\nprocesses: [{name: 'my proc', components: []}]\n"),
             Catch::Contains("processes[0].name: 'my proc' is not a valid name (letters, digits, "
                             "'_', '-')"));
  CHECK_THAT(
      error_of(
          "name: d\ndomain_id: 1\nprocesses: [{name: p, components: [{name: a-b, type: t}]}]\n"),
      Catch::Contains("processes[0].components[0].name: 'a-b' is not a valid name (letters, "
                      "digits, '_')"));
  CHECK(flisp::core::is_valid_topic_name("a/b_c/D9"));
  CHECK_FALSE(flisp::core::is_valid_topic_name(""));
  CHECK_FALSE(flisp::core::is_valid_topic_name("a b"));
}

TEST_CASE("deployment: names are unique", "[deployment]") {
  const std::string two_processes = R"(name: d
domain_id: 1
processes:
  - name: p
    components: [{name: c, type: t}]
  - name: q
    components: [{name: c, type: t}]
)";
  CHECK(error_of(two_processes) ==
        "demo.yaml:7:25: processes[1].components[0].name: component name 'c' is already used by "
        "processes[0].components[0].name (demo.yaml:5:25)");
  const std::string same_process = R"(name: d
domain_id: 1
processes:
  - name: p
    components: [{name: a, type: t}]
  - name: p
    components: [{name: b, type: t}]
)";
  CHECK_THAT(error_of(same_process),
             Catch::Contains("processes[1].name: process name 'p' is already used by "
                             "processes[0].name"));
  CHECK_THAT(error_of(std::string(kMinimal) +
                      "hosts: [{name: h, address: 1.1.1.1}, {name: h, address: 1.1.1.2}]\n"),
             Catch::Contains("hosts[1].name: host name 'h' is already used by hosts[0].name"));
}

TEST_CASE("deployment: processes name their host when there are several", "[deployment]") {
  const std::string hosts =
      "hosts: [{name: ugv, address: 1.1.1.1}, {name: uav, address: 1.1.1.2}]\n";
  CHECK_THAT(error_of(std::string(kMinimal) + hosts),
             Catch::Contains("demo.yaml:4:5: processes[0]: missing required key 'host' (the "
                             "deployment has 2 hosts: ugv, uav)"));
  const std::string one_host = "hosts: [{name: robot, address: 1.1.1.1}]\n";
  CHECK(parse_deployment(std::string(kMinimal) + one_host, "d.yaml").processes[0].host == "robot");
  CHECK_THAT(error_of("name: d\ndomain_id: 1\n" + hosts +
                      "processes: [{name: p, host: ugb, components: [{name: c, type: t}]}]\n"),
             Catch::Contains("processes[0].host: 'ugb' is not a host of the deployment; hosts: "
                             "ugv, uav"));
  CHECK_THAT(error_of(std::string(kMinimal) + "hosts: []\n"),
             Catch::Contains("hosts: must list at least one host"));
}

TEST_CASE("deployment: wrong shapes", "[deployment]") {
  CHECK_THAT(error_of("- a\n- b\n"), Catch::Contains("demo.yaml:1:1: expected a mapping"));
  CHECK_THAT(error_of("name: d\ndomain_id: 1\nprocesses: {p: 1}\n"),
             Catch::Contains("processes: expected a list, got a mapping"));
  CHECK_THAT(error_of(with_component_line("params: [1, 2]")),
             Catch::Contains("processes[0].components[0].params: expected a mapping of parameter "
                             "names to values, got a list"));
  CHECK_THAT(error_of(with_component_line("remap: [cloud]")),
             Catch::Contains("remap: expected a mapping of port names to topics"));
  CHECK_THAT(error_of("name: [d]\ndomain_id: 1\n"),
             Catch::Contains("name: expected a string, got a list"));
}

TEST_CASE("deployment: duplicate keys and syntax errors are located", "[deployment]") {
  CHECK(error_of("name: d\ndomain_id: 1\nname: e\n") == "demo.yaml:3:1: duplicate key 'name'");
  CHECK_THAT(error_of(with_component_line("params: {rate_hz: 1, rate_hz: 2}")),
             Catch::Contains("demo.yaml:8:30: duplicate key 'rate_hz'"));
  try {
    parse_deployment("name: d\nprocesses: [\n", "demo.yaml");
    FAIL("no error");
  } catch (const ConfigError& e) {
    CHECK(e.where().file == "demo.yaml");
    CHECK(e.where().line >= 2);
    CHECK_THAT(e.message(), Catch::StartsWith("YAML syntax error: "));
  }
}

TEST_CASE("deployment: a directory is not a deployment file", "[deployment]") {
  CHECK_THROWS_WITH(load_deployment("/tmp"),
                    "/tmp: cannot read the deployment file (it is a directory)");
}

TEST_CASE("deployment: a missing file is an error naming the path", "[deployment]") {
  try {
    load_deployment("/nonexistent/demo.yaml");
    FAIL("no error");
  } catch (const ConfigError& e) {
    CHECK(e.where().file == "/nonexistent/demo.yaml");
    CHECK(std::string(e.what()) ==
          "/nonexistent/demo.yaml: cannot read the deployment file (No such file or directory)");
  }
}
