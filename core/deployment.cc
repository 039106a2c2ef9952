#include "core/deployment.h"

#include <arpa/inet.h>
#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <utility>

namespace flisp::core {

QoS QoSOverride::apply_to(QoS qos) const {
  if (reliability) qos.reliability = *reliability;
  if (durability) qos.durability = *durability;
  if (depth) qos.depth = *depth;
  if (when_busy) qos.when_busy = *when_busy;
  if (run_inline) qos.run_inline = *run_inline;
  return qos;
}

std::string ComponentSpec::topic_of(const std::string& port) const {
  const auto it = remap.find(port);
  return it == remap.end() ? port : it->second;
}

const ProcessSpec* Deployment::find_process(const std::string& process_name) const {
  for (const ProcessSpec& process : processes) {
    if (process.name == process_name) return &process;
  }
  return nullptr;
}

const HostSpec* Deployment::find_host(const std::string& host_name) const {
  for (const HostSpec& host : hosts) {
    if (host.name == host_name) return &host;
  }
  return nullptr;
}

bool is_valid_topic_name(const std::string& topic) {
  if (topic.empty() || topic.front() == '/' || topic.back() == '/') return false;
  if (topic.find("//") != std::string::npos) return false;
  for (const char c : topic) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '/';
    if (!ok) return false;
  }
  return true;
}

namespace {

constexpr uint32_t kMaxDomainId = 232;  // Fast DDS ports 7400 + 250 * domain stay below 65536
constexpr uint32_t kMaxShmSegmentMib = 1024;
constexpr uint32_t kMaxUdpBufferMib = 64;
constexpr uint32_t kMaxQueueDepth = 10000;
constexpr uint32_t kBytesPerMib = 1u << 20;

// One node of the document with its path ("processes[1].components[0].qos") and
// where it was written (for a null value: where its key was).
struct Entry {
  YAML::Node node;
  std::string path;
  SourceLocation where;
};

SourceLocation location_of(const YAML::Node& node, const std::string& file) {
  const YAML::Mark mark = node.Mark();
  return {file, mark.line >= 0 ? mark.line + 1 : 0, mark.column >= 0 ? mark.column + 1 : 0};
}

std::string join(const std::vector<std::string>& parts) {
  std::string text;
  for (const std::string& part : parts) text += (text.empty() ? "" : ", ") + part;
  return text;
}

[[noreturn]] void fail(const SourceLocation& where, const std::string& path,
                       const std::string& message) {
  throw ConfigError(where, path.empty() ? message : path + ": " + message);
}

/// Rejects the value of `entry`, which should have been `expected` ("an integer in [0, 232]").
[[noreturn]] void reject(const Entry& entry, const std::string& expected) {
  const YAML::Node& node = entry.node;
  if (node.IsScalar()) fail(entry.where, entry.path, "'" + node.Scalar() + "' is not " + expected);
  if (!node.IsSequence() && !node.IsMap()) {
    fail(entry.where, entry.path, "has no value; expected " + expected);
  }
  fail(entry.where, entry.path,
       "expected " + expected + ", got " + (node.IsSequence() ? "a list" : "a mapping"));
}

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }

  Entry root(const YAML::Node& node) const { return {node, "", location_of(node, file_)}; }

  /// Checks that `map` is a mapping (null: an empty one) whose keys are all in `allowed`.
  void expect_keys(const Entry& map, const std::vector<std::string>& allowed) const {
    if (map.node.IsNull()) return;
    if (!map.node.IsMap()) reject(map, "a mapping with keys {" + join(allowed) + "}");
    for (const auto& pair : map.node) {
      const std::string key = pair.first.Scalar();
      bool known = false;
      for (const std::string& name : allowed) known = known || name == key;
      if (!known) {
        fail(location_of(pair.first, file_), map.path,
             "unknown key '" + key + "'; allowed keys: " + join(allowed));
      }
    }
  }

  std::optional<Entry> find(const Entry& map, const std::string& key) const {
    for (const auto& pair : map.node) {
      if (pair.first.Scalar() != key) continue;
      const YAML::Node& value = pair.second;
      return Entry{value, map.path.empty() ? key : map.path + "." + key,
                   location_of(value.IsNull() ? pair.first : value, file_)};
    }
    return std::nullopt;
  }

  Entry need(const Entry& map, const std::string& key) const {
    if (auto entry = find(map, key)) return *entry;
    fail(map.where, map.path, "missing required key '" + key + "'");
  }

  /// Calls `visit(key, key_location, value)` for each pair of a mapping (null: none).
  void for_each_pair(const Entry& map, const std::string& what,
                     const std::function<void(const std::string&, const SourceLocation&,
                                              const Entry&)>& visit) const {
    if (map.node.IsNull()) return;
    if (!map.node.IsMap()) reject(map, "a mapping of " + what);
    for (const auto& pair : map.node) {
      const std::string key = pair.first.Scalar();
      const YAML::Node& value = pair.second;
      visit(key, location_of(pair.first, file_),
            Entry{value, map.path + "." + key,
                  location_of(value.IsNull() ? pair.first : value, file_)});
    }
  }

  /// The elements of a list (null: none).
  std::vector<Entry> elements(const Entry& entry) const {
    std::vector<Entry> result;
    if (entry.node.IsNull()) return result;
    if (!entry.node.IsSequence()) reject(entry, "a list");
    for (const YAML::Node& element : entry.node) {
      const std::string path = entry.path + "[" + std::to_string(result.size()) + "]";
      result.push_back({element, path, location_of(element, file_)});
    }
    return result;
  }

  std::string text(const Entry& entry) const {
    if (!entry.node.IsScalar()) reject(entry, "a string");
    return entry.node.Scalar();
  }

  std::string non_empty_text(const Entry& entry) const {
    std::string value = text(entry);
    if (value.empty()) fail(entry.where, entry.path, "must not be empty");
    return value;
  }

  bool boolean(const Entry& entry) const {
    const std::string text = entry.node.IsScalar() ? entry.node.Scalar() : "";
    if (text == "true") return true;
    if (text == "false") return false;
    reject(entry, "one of {true, false}");
  }

  uint32_t integer(const Entry& entry, uint32_t min, uint32_t max) const {
    const std::string text = entry.node.IsScalar() ? entry.node.Scalar() : "";
    uint64_t value = 0;
    const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
    const bool parsed =
        !text.empty() && result.ec == std::errc() && result.ptr == text.data() + text.size();
    if (!parsed || value < min || value > max) {
      reject(entry, "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
    }
    return static_cast<uint32_t>(value);
  }

  template <class E>
  E choice(const Entry& entry, const std::vector<std::pair<std::string, E>>& choices) const {
    const std::string text = entry.node.IsScalar() ? entry.node.Scalar() : "";
    std::vector<std::string> names;
    for (const auto& [label, value] : choices) {
      if (label == text) return value;
      names.push_back(label);
    }
    reject(entry, "one of {" + join(names) + "}");
  }

  /// A name made of letters, digits, '_' and (when `allow_dash`) '-'.
  std::string name_of(const Entry& entry, bool allow_dash) const {
    const std::string text = non_empty_text(entry);
    for (const char c : text) {
      const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '_' || (allow_dash && c == '-');
      if (!ok) {
        fail(entry.where, entry.path,
             "'" + text + "' is not a valid name (letters, digits, '_'" +
                 (allow_dash ? ", '-'" : "") + ")");
      }
    }
    return text;
  }

  std::string topic(const Entry& entry) const {
    const std::string name = text(entry);
    if (!is_valid_topic_name(name)) {
      fail(entry.where, entry.path,
           "'" + name +
               "' is not a valid topic name (letters, digits, '_' and '/', no leading, "
               "trailing or double '/')");
    }
    return name;
  }

  std::string ipv4(const Entry& entry) const {
    const std::string address = text(entry);
    in_addr parsed{};
    if (inet_pton(AF_INET, address.c_str(), &parsed) != 1) {
      fail(entry.where, entry.path,
           "'" + address + "' is not an IPv4 address (four numbers 0..255, e.g. 192.168.1.10)");
    }
    return address;
  }

  std::vector<std::string> ipv4_list(const Entry& entry) const {
    std::vector<std::string> addresses;
    for (const Entry& element : elements(entry)) addresses.push_back(ipv4(element));
    return addresses;
  }

 private:
  std::string file_;
};

/// Names already used, to report a second use with the place of the first.
class UniqueNames {
 public:
  explicit UniqueNames(std::string what) : what_(std::move(what)) {}
  void add(const std::string& name, const Entry& entry) {
    for (const auto& [used, first] : used_) {
      if (used == name) {
        fail(entry.where, entry.path,
             what_ + " '" + name + "' is already used by " + first.path + " (" +
                 first.where.to_string() + ")");
      }
    }
    used_.emplace_back(name, entry);
  }

 private:
  std::string what_;
  std::vector<std::pair<std::string, Entry>> used_;
};

ClockSpec read_clock(const Reader& reader, const Entry& entry) {
  ClockSpec clock;
  reader.expect_keys(entry, {"mode", "topic"});
  if (const auto mode = reader.find(entry, "mode")) {
    clock.mode = reader.choice<ClockMode>(*mode, {{"real", ClockMode::kReal},
                                                  {"simulated", ClockMode::kSimulated},
                                                  {"lockstep", ClockMode::kLockstep}});
  }
  if (const auto topic = reader.find(entry, "topic")) clock.topic = reader.topic(*topic);
  return clock;
}

TransportSpec read_transport(const Reader& reader, const Entry& entry) {
  TransportSpec transport;
  reader.expect_keys(entry, {"shared_memory", "shm_segment_mib", "udp", "udp_buffer_mib",
                             "interfaces", "peers", "multicast_discovery"});
  if (const auto e = reader.find(entry, "shared_memory")) {
    transport.shared_memory = reader.boolean(*e);
  }
  if (const auto e = reader.find(entry, "shm_segment_mib")) {
    transport.shm_segment_bytes = reader.integer(*e, 1, kMaxShmSegmentMib) * kBytesPerMib;
  }
  if (const auto e = reader.find(entry, "udp")) transport.udp = reader.boolean(*e);
  if (const auto e = reader.find(entry, "udp_buffer_mib")) {
    transport.udp_buffer_bytes = reader.integer(*e, 1, kMaxUdpBufferMib) * kBytesPerMib;
  }
  if (const auto e = reader.find(entry, "interfaces")) {
    transport.interfaces = reader.ipv4_list(*e);
  }
  if (const auto e = reader.find(entry, "peers")) transport.peers = reader.ipv4_list(*e);
  if (const auto e = reader.find(entry, "multicast_discovery")) {
    transport.multicast_discovery = reader.boolean(*e);
  }
  return transport;
}

// `security: {enabled: true, dir: DIR}`; DIR relative to the deployment file.
SecuritySpec read_security(const Reader& reader, const Entry& entry, const std::string& file) {
  reader.expect_keys(entry, {"enabled", "dir"});
  SecuritySpec security;
  security.enabled = reader.boolean(reader.need(entry, "enabled"));
  std::filesystem::path dir = reader.non_empty_text(reader.need(entry, "dir"));
  if (dir.is_relative()) dir = std::filesystem::absolute(std::filesystem::path(file).parent_path() / dir);
  security.dir = dir.lexically_normal().string();
  return security;
}

std::vector<HostSpec> read_hosts(const Reader& reader, const std::optional<Entry>& entry) {
  if (!entry) return {HostSpec{"localhost", "127.0.0.1", {}}};
  std::vector<HostSpec> hosts;
  UniqueNames names("host name");
  for (const Entry& element : reader.elements(*entry)) {
    reader.expect_keys(element, {"name", "address"});
    const Entry name = reader.need(element, "name");
    HostSpec host{reader.name_of(name, true), reader.ipv4(reader.need(element, "address")),
                  element.where};
    names.add(host.name, name);
    hosts.push_back(std::move(host));
  }
  if (hosts.empty()) {
    fail(entry->where, entry->path,
         "must list at least one host (or leave 'hosts' out for one host 'localhost' at "
         "127.0.0.1)");
  }
  return hosts;
}

QoSOverride read_qos_override(const Reader& reader, const Entry& entry,
                              const SourceLocation& where) {
  QoSOverride qos;
  qos.where = where;
  reader.expect_keys(entry, {"reliability", "durability", "depth", "when_busy", "run_inline"});
  if (const auto e = reader.find(entry, "reliability")) {
    qos.reliability = reader.choice<Reliability>(
        *e, {{to_string(Reliability::kReliable), Reliability::kReliable},
             {to_string(Reliability::kBestEffort), Reliability::kBestEffort}});
  }
  if (const auto e = reader.find(entry, "durability")) {
    qos.durability = reader.choice<Durability>(
        *e, {{to_string(Durability::kVolatile), Durability::kVolatile},
             {to_string(Durability::kTransientLocal), Durability::kTransientLocal}});
  }
  if (const auto e = reader.find(entry, "depth")) {
    qos.depth = reader.integer(*e, 1, kMaxQueueDepth);
  }
  if (const auto e = reader.find(entry, "when_busy")) {
    qos.when_busy =
        reader.choice<WhenBusy>(*e, {{to_string(WhenBusy::kKeepLatest), WhenBusy::kKeepLatest},
                                     {to_string(WhenBusy::kQueue), WhenBusy::kQueue}});
  }
  if (const auto e = reader.find(entry, "run_inline")) qos.run_inline = reader.boolean(*e);
  return qos;
}

ComponentSpec read_component(const Reader& reader, const Entry& entry, UniqueNames& names) {
  reader.expect_keys(entry, {"name", "type", "params", "remap", "qos"});
  ComponentSpec component;
  component.where = entry.where;
  const Entry name = reader.need(entry, "name");
  component.name = reader.name_of(name, false);
  names.add(component.name, name);
  component.type = reader.non_empty_text(reader.need(entry, "type"));
  if (const auto params = reader.find(entry, "params")) {
    if (!params->node.IsMap() && !params->node.IsNull()) {
      reject(*params, "a mapping of parameter names to values");
    }
    component.parameters = ParameterTree(params->node, reader.file());
  }
  if (const auto remap = reader.find(entry, "remap")) {
    reader.for_each_pair(*remap, "port names to topics",
                         [&](const std::string& port, const SourceLocation&, const Entry& topic) {
                           component.remap[port] = reader.topic(topic);
                         });
  }
  if (const auto qos = reader.find(entry, "qos")) {
    reader.for_each_pair(
        *qos, "port names to QoS settings",
        [&](const std::string& port, const SourceLocation& where, const Entry& settings) {
          component.qos[port] = read_qos_override(reader, settings, where);
        });
  }
  return component;
}

ProcessSpec read_process(const Reader& reader, const Entry& entry,
                         const std::vector<HostSpec>& hosts, UniqueNames& component_names) {
  reader.expect_keys(entry, {"name", "host", "ends_launch", "components"});
  ProcessSpec process;
  process.where = entry.where;
  process.name = reader.name_of(reader.need(entry, "name"), true);
  std::vector<std::string> host_names;
  for (const HostSpec& host : hosts) host_names.push_back(host.name);
  if (const auto host = reader.find(entry, "host")) {
    process.host = reader.text(*host);
    bool known = false;
    for (const std::string& host_name : host_names) known = known || host_name == process.host;
    if (!known) {
      fail(host->where, host->path,
           "'" + process.host + "' is not a host of the deployment; hosts: " + join(host_names));
    }
  } else if (hosts.size() == 1) {
    process.host = hosts.front().name;
  } else {
    fail(entry.where, entry.path,
         "missing required key 'host' (the deployment has " + std::to_string(hosts.size()) +
             " hosts: " + join(host_names) + ")");
  }
  if (const auto ends_launch = reader.find(entry, "ends_launch")) {
    process.ends_launch = reader.boolean(*ends_launch);
  }
  const Entry components = reader.need(entry, "components");
  for (const Entry& element : reader.elements(components)) {
    process.components.push_back(read_component(reader, element, component_names));
  }
  if (process.components.empty()) {
    fail(components.where, components.path, "must list at least one component");
  }
  return process;
}

}  // namespace

Deployment parse_deployment(const std::string& yaml_text, const std::string& file,
                            const std::vector<std::string>& argument_options) {
  std::vector<DeploymentArgument> arguments = resolve_arguments(yaml_text, file, argument_options);
  // Syntax, duplicate keys and a top-level mapping are checked by the tree.
  const ParameterTree document =
      ParameterTree::parse(substitute_arguments(yaml_text, file, arguments), file);
  const Reader reader(file);
  const Entry root = reader.root(document.node());
  reader.expect_keys(root, {"name", "domain_id", "arguments", "clock", "transport", "security",
                            "hosts", "processes", "external_topics"});

  Deployment deployment;
  deployment.file = file;
  deployment.arguments = std::move(arguments);
  deployment.name = reader.non_empty_text(reader.need(root, "name"));
  deployment.domain_id = reader.integer(reader.need(root, "domain_id"), 0, kMaxDomainId);
  if (const auto clock = reader.find(root, "clock")) {
    deployment.clock = read_clock(reader, *clock);
  }
  if (const auto transport = reader.find(root, "transport")) {
    deployment.transport = read_transport(reader, *transport);
  }
  if (const auto security = reader.find(root, "security")) {
    deployment.transport.security = read_security(reader, *security, file);
  }
  deployment.hosts = read_hosts(reader, reader.find(root, "hosts"));

  const Entry processes = reader.need(root, "processes");
  UniqueNames process_names("process name");
  UniqueNames component_names("component name");
  for (const Entry& element : reader.elements(processes)) {
    ProcessSpec process = read_process(reader, element, deployment.hosts, component_names);
    process_names.add(process.name, reader.need(element, "name"));
    deployment.processes.push_back(std::move(process));
  }
  if (deployment.processes.empty()) {
    fail(processes.where, processes.path, "must list at least one process");
  }

  if (const auto external = reader.find(root, "external_topics")) {
    UniqueNames topics("topic");
    for (const Entry& element : reader.elements(*external)) {
      deployment.external_topics.push_back(reader.topic(element));
      topics.add(deployment.external_topics.back(), element);
    }
  }
  return deployment;
}

Deployment load_deployment(const std::string& path, const std::vector<std::string>& argument_options) {
  std::error_code ignored;
  if (std::filesystem::is_directory(path, ignored)) {
    throw ConfigError({path, 0, 0}, "cannot read the deployment file (it is a directory)");
  }
  std::ifstream in(path);
  if (!in) {
    throw ConfigError({path, 0, 0}, std::string("cannot read the deployment file (") +
                                        std::strerror(errno) + ")");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse_deployment(text.str(), path, argument_options);
}

}  // namespace flisp::core
