#include "core/deployment_check.h"

#include <algorithm>
#include <exception>
#include <memory>
#include <set>

#include "core/component_registry.h"
#include "core/recording_context.h"
#include "core/runtime/framework_topics.h"

namespace flisp::core {

namespace {

std::string label(const ComponentSpec& component) {
  return "component '" + component.name + "' (" + component.type + ")";
}

std::string registered_types() {
  std::string names;
  for (const ComponentTypeEntry* entry : ComponentRegistry::all()) {
    names += (names.empty() ? "" : ", ") + entry->type_name;
  }
  return names.empty() ? "none (is the component library linked?)" : names;
}

std::string port_list(const RecordingContext& context) {
  std::string names;
  for (const DeclaredPort& port : context.ports()) {
    names += (names.empty() ? "" : ", ") + port.port + (port.is_input ? " (input)" : " (output)");
  }
  return names.empty() ? "the component declares no ports" : "ports: " + names;
}

/// One recorded port and the component that declared it.
struct PortRef {
  const ComponentSpec* component;
  const DeclaredPort* port;

  std::string describe() const {
    return std::string(port->is_input ? "input" : "output") + " '" + port->port + "' of " +
           label(*component);
  }
};

class Checker {
 public:
  explicit Checker(const Deployment& deployment) : deployment_(deployment) {
    report_.deployment = deployment.name;
    report_.file = deployment.file;
    report_.processes = static_cast<int>(deployment.processes.size());
  }

  DeploymentCheckReport run() {
    for (const ProcessSpec& process : deployment_.processes) {
      for (const ComponentSpec& component : process.components) check_component(component);
    }
    check_topics();
    report_.status = report_.problems.empty() ? DeploymentCheckReport::Status::kValid
                                              : DeploymentCheckReport::Status::kInvalid;
    return std::move(report_);
  }

 private:
  void problem(const SourceLocation& where, const std::string& message) {
    report_.problems.push_back({where, message});
  }

  void check_component(const ComponentSpec& spec) {
    ++report_.components;
    const ComponentTypeEntry* entry = ComponentRegistry::find(spec.type);
    if (entry == nullptr) {
      problem(spec.where, "component '" + spec.name + "': type '" + spec.type +
                              "' is not registered; registered types: " + registered_types());
      ++report_.unconstructed;
      return;
    }
    auto context = std::make_unique<RecordingContext>(spec, deployment_.clock.mode);
    if (!construct(spec, *entry, *context)) {
      ++report_.unconstructed;
      return;
    }
    check_keys(spec, *context);
    for (const DeclaredPort& port : context->ports()) {
      (port.is_input ? inputs_ : outputs_).push_back({&spec, &port});
    }
    contexts_.push_back(std::move(context));
  }

  /// Constructs and destroys the component; false (and a problem) if it throws.
  bool construct(const ComponentSpec& spec, const ComponentTypeEntry& entry,
                 RecordingContext& context) {
    try {
      entry.factory(context);
      return true;
    } catch (const ConfigError& e) {
      problem(e.where().to_string().empty() ? spec.where : e.where(), e.message());
    } catch (const std::exception& e) {
      problem(spec.where, label(spec) + ": constructor failed: " + e.what());
    } catch (...) {
      problem(spec.where, label(spec) + ": constructor failed with an unknown exception");
    }
    return false;
  }

  void check_keys(const ComponentSpec& spec, const RecordingContext& context) {
    for (const auto& [port, topic] : spec.remap) {
      if (context.find_port(port) == nullptr) {
        problem(spec.where, label(spec) + ": remap key '" + port + "' (-> '" + topic +
                                "') is not a port; " + port_list(context));
      }
    }
    for (const auto& [port, qos] : spec.qos) {
      const DeclaredPort* declared = context.find_port(port);
      if (declared == nullptr) {
        problem(qos.where,
                label(spec) + ": qos key '" + port + "' is not a port; " + port_list(context));
      } else if (!declared->is_input && (qos.when_busy || qos.run_inline)) {
        const char* key = qos.when_busy ? "when_busy" : "run_inline";
        problem(qos.where, label(spec) + ": qos." + port + "." + key +
                               " applies to inputs only; '" + port + "' is an output");
      }
    }
  }

  void check_topics() {
    std::set<std::string> topics;
    for (const PortRef& ref : outputs_) topics.insert(ref.port->topic);
    for (const PortRef& ref : inputs_) topics.insert(ref.port->topic);
    report_.topics = static_cast<int>(topics.size());

    for (std::size_t i = 0; i < outputs_.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        if (outputs_[i].port->topic != outputs_[j].port->topic) continue;
        problem(outputs_[i].component->where,
                "topic '" + outputs_[i].port->topic + "' is published by two outputs: " +
                    outputs_[j].describe() + " (" + outputs_[j].component->where.to_string() +
                    ") and " + outputs_[i].describe() + "; remap one of them");
        break;
      }
    }
    for (const PortRef& input : inputs_) check_input(input);
  }

  void check_input(const PortRef& input) {
    const std::string& topic = input.port->topic;
    const SourceLocation& where = input.component->where;
    bool fed = false;
    for (const PortRef& output : outputs_) {
      if (output.port->topic != topic) continue;
      fed = true;
      if (output.port->type->dds_type_name != input.port->type->dds_type_name) {
        problem(where, "topic '" + topic + "': " + output.describe() + " publishes " +
                           output.port->type->dds_type_name + " but " + input.describe() +
                           " expects " + input.port->type->dds_type_name);
        continue;
      }
      check_qos(topic, output, input);
    }
    // The framework's processes acknowledge ticks on this topic in lock-step
    // mode; in simulated mode nobody does, and a clock source needs none.
    if (topic == runtime::kClockAckTopic && deployment_.clock.mode != ClockMode::kReal) return;
    // Every process publishes its components' health and log records.
    if (topic == runtime::kHealthTopic || topic == runtime::kLogTopic) return;
    const auto& external = deployment_.external_topics;
    if (fed || report_.unconstructed > 0 ||
        std::find(external.begin(), external.end(), topic) != external.end()) {
      return;
    }
    problem(where, input.describe() + " reads topic '" + topic + "' (" +
                       input.port->type->idl_name +
                       ") that no output of the deployment publishes; remap it to one, or "
                       "list it in external_topics if it comes from outside" +
                       same_type_outputs(*input.port->type));
  }

  void check_qos(const std::string& topic, const PortRef& output, const PortRef& input) {
    const QoS& in = input.port->qos;
    const QoS& out = output.port->qos;
    if (in.reliability == Reliability::kReliable && out.reliability == Reliability::kBestEffort) {
      problem(input.component->where,
              "topic '" + topic + "': " + input.describe() + " is reliable but " +
                  output.describe() +
                  " is best_effort, so DDS will not connect them; make the input best_effort "
                  "or the output reliable");
    }
    if (in.durability == Durability::kTransientLocal && out.durability == Durability::kVolatile) {
      problem(input.component->where,
              "topic '" + topic + "': " + input.describe() + " is transient_local but " +
                  output.describe() +
                  " is volatile, so DDS will not connect them; make the input volatile or the "
                  "output transient_local");
    }
  }

  /// " (topics of that type: 'a' from component 'x', ...)" or "".
  std::string same_type_outputs(const TypeInfo& type) const {
    std::string list;
    for (const PortRef& output : outputs_) {
      if (output.port->type->dds_type_name != type.dds_type_name) continue;
      list += (list.empty() ? "" : ", ") + std::string("'") + output.port->topic +
              "' from component '" + output.component->name + "'";
    }
    return list.empty() ? "" : " (topics of that type: " + list + ")";
  }

  const Deployment& deployment_;
  DeploymentCheckReport report_;
  std::vector<std::unique_ptr<RecordingContext>> contexts_;  // own the recorded ports
  std::vector<PortRef> outputs_;
  std::vector<PortRef> inputs_;
};

}  // namespace

std::string DeploymentProblem::to_string() const {
  const std::string prefix = where.to_string();
  return prefix.empty() ? message : prefix + ": " + message;
}

std::string DeploymentCheckReport::brief_report() const {
  std::string text = "deployment '" + deployment + "' (" + file + "): ";
  if (ok()) {
    text += "valid: " + std::to_string(processes) + " processes, " + std::to_string(components) +
            " components, " + std::to_string(topics) + " topics\n";
  } else {
    text +=
        std::to_string(problems.size()) + (problems.size() == 1 ? " problem" : " problems") + "\n";
  }
  for (const DeploymentProblem& problem : problems) text += problem.to_string() + "\n";
  if (unconstructed > 0) {
    text += "(inputs without a publisher not checked: " + std::to_string(unconstructed) +
            " component(s) could not be constructed)\n";
  }
  return text;
}

DeploymentCheckReport check_deployment(const Deployment& deployment) {
  return Checker(deployment).run();
}

}  // namespace flisp::core
