// A deployment file: which components run in which process on which host, with
// their parameters, topic remaps and QoS overrides, and the DDS settings.
// Schema and examples: docs/deployment.md.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/clock.h"
#include "core/deployment_arguments.h"
#include "core/errors.h"
#include "core/parameter_tree.h"
#include "core/qos.h"

namespace flisp::core {

/// A QoS override from the config: only the fields written there are set.
struct QoSOverride {
  std::optional<Reliability> reliability;
  std::optional<Durability> durability;
  std::optional<uint32_t> depth;
  std::optional<WhenBusy> when_busy;
  std::optional<bool> run_inline;
  SourceLocation where;

  QoS apply_to(QoS qos) const;
};

struct ComponentSpec {
  std::string name;                           ///< instance name, unique in the deployment
  std::string type;                           ///< registered component type
  ParameterTree parameters;                   ///< `params:` mapping
  std::map<std::string, std::string> remap;   ///< port name -> topic
  std::map<std::string, QoSOverride> qos;     ///< port name -> override
  SourceLocation where;

  /// Topic of a port: its remap, else the port name itself.
  std::string topic_of(const std::string& port) const;
};

struct ProcessSpec {
  std::string name;                     ///< unique in the deployment
  std::string host;                     ///< name of the host it runs on
  /// When this process finishes (a component's request_shutdown), flisp launch
  /// stops the others: a mission whose monitor ends it.
  bool ends_launch = false;
  std::vector<ComponentSpec> components;
  SourceLocation where;
};

struct HostSpec {
  std::string name;
  std::string address;                  ///< IP address other hosts reach it at
  SourceLocation where;
};

/// DDS Security (Fast DDS built-in plugins: PKI-DH, Access-Permissions,
/// AES-GCM-GMAC) with the files `flisp security init` makes (docs/security.md).
struct SecuritySpec {
  bool enabled = false;
  std::string dir;       ///< absolute: the deployment's `security.dir`, relative to its file
  /// Whose certificate and permissions a participant uses: a process uses its
  /// host's; a tool its --identity (default "operator").
  std::string identity;
};

struct TransportSpec {
  bool shared_memory = true;            ///< same-host traffic through shared memory
  uint32_t shm_segment_bytes = 16u << 20;  ///< per-participant segment; >= 4x largest sample
  bool udp = true;
  uint32_t udp_buffer_bytes = 4u << 20;    ///< socket send/receive buffers
  std::vector<std::string> interfaces;     ///< UDP interface allow-list (empty: all)
  std::vector<std::string> peers;          ///< unicast discovery peers (IP addresses)
  bool multicast_discovery = true;
  SecuritySpec security;                   ///< from the deployment's top-level `security`
};

struct ClockSpec {
  ClockMode mode = ClockMode::kReal;
  std::string topic = "flisp/clock";     ///< ClockTick topic in simulated modes
};

struct Deployment {
  std::string file;                     ///< path it was loaded from
  std::string name;
  uint32_t domain_id = 0;               ///< DDS domain, 0..232
  TransportSpec transport;
  ClockSpec clock;
  std::vector<HostSpec> hosts;
  std::vector<ProcessSpec> processes;
  std::vector<std::string> external_topics;  ///< inputs fed from outside the deployment
  std::vector<DeploymentArgument> arguments;  ///< declared arguments with the values used

  const ProcessSpec* find_process(const std::string& name) const;
  const HostSpec* find_host(const std::string& name) const;
};

/// Topic names: letters, digits, '_' and '/', not starting or ending with '/',
/// no "//" (e.g. "demo/points").
bool is_valid_topic_name(const std::string& topic);

/// Loads and checks the structure of a deployment file (keys, types, names,
/// uniqueness), after substituting its arguments (deployment_arguments.h) with
/// `argument_options` from the command line ("--world", "x.yaml", "--fast").
/// Throws ConfigError with file, line and key on any problem. Component types
/// and parameters are checked by check_deployment().
Deployment load_deployment(const std::string& path,
                           const std::vector<std::string>& argument_options = {});
/// Same, from text (tests); `file` names it in errors.
Deployment parse_deployment(const std::string& yaml_text, const std::string& file,
                            const std::vector<std::string>& argument_options = {});

}  // namespace flisp::core
