// `flisp check`: everything that can be known about a deployment without
// starting it. Each component is constructed once in a RecordingContext (its
// parameters validated, its ports recorded, nothing published), then the
// topics are wired on paper.
//
//   const DeploymentCheckReport report = check_deployment(load_deployment("demo.yaml"));
//   if (!report.ok()) { std::cerr << report.brief_report(); return 1; }
#pragma once

#include <string>
#include <vector>

#include "core/deployment.h"
#include "core/errors.h"

namespace flisp::core {

struct DeploymentProblem {
  SourceLocation where;  ///< the component (or its qos entry) the problem is about
  std::string message;   ///< may span lines; later lines carry their own location

  /// "file:line:col: message"
  std::string to_string() const;
};

struct DeploymentCheckReport {
  enum class Status { kValid, kInvalid };

  Status status = Status::kValid;
  std::string deployment;  ///< deployment name
  std::string file;
  int processes = 0;
  int components = 0;
  int topics = 0;  ///< distinct topics of all recorded ports
  /// Components that could not be constructed; when > 0, inputs without a
  /// publisher are not reported (the missing publisher may be among them).
  int unconstructed = 0;
  /// Component problems in deployment order, then topic problems.
  std::vector<DeploymentProblem> problems;

  bool ok() const { return status == Status::kValid; }
  /// One summary line, then one line per problem.
  std::string brief_report() const;
};

/// Checks, reporting every problem found (never throws ConfigError):
/// - every component type is registered (the message lists the registered types);
/// - every component constructs with its parameters (ConfigError and any other
///   exception from its constructor is reported at the component);
/// - every remap and qos key names a declared port; when_busy only on inputs;
/// - no two outputs publish one topic;
/// - every input's topic has an output of the same type (TypeInfo::dds_type_name)
///   in the deployment, or is listed in external_topics;
/// - an output and an input on one topic agree on the type (both components,
///   ports and types are named) and have DDS-compatible QoS (a reliable input
///   needs a reliable output, a transient_local input a transient_local output).
DeploymentCheckReport check_deployment(const Deployment& deployment);

}  // namespace flisp::core
