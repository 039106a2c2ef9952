// A ComponentContext that records what a component declares (ports with their
// remapped topics and effective QoS, timers, handlers) without any transport:
// outputs drop what is published, the logger writes to stderr, the clock reads 0.
// `flisp check` constructs every component with one to learn its ports:
//
//   RecordingContext context(spec, deployment.clock.mode);
//   std::unique_ptr<Component> component = entry->factory(context);
//   for (const DeclaredPort& port : context.ports()) { ... port.topic, *port.type ... }
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/component.h"
#include "core/deployment.h"

namespace flisp::core {

struct DeclaredPort {
  std::string port;      ///< name the component declared
  std::string topic;     ///< topic after the deployment's remap
  const TypeInfo* type;  ///< message type (never null)
  QoS qos;               ///< declared QoS with the deployment's override applied
  bool is_input;
  ErasedHandler handler;  ///< inputs: the component's handler; outputs: empty
};

struct DeclaredTimer {
  std::string name;
  double period_s;  ///< > 0 and finite [s]
  std::function<void()> handler;
};

class RecordingContext : public ComponentContext {
 public:
  /// Logs to stderr as "[level] <instance>: text"; the clock reads 0 in
  /// `clock_mode`. `spec` is copied.
  RecordingContext(const ComponentSpec& spec, ClockMode clock_mode);
  ~RecordingContext() override;

  const std::string& instance_name() const override;
  const std::string& type_name() const override;
  const ParameterTree* parameters() const override;
  Logger& logger() override;
  const Clock& clock() const override;

  /// Each throws ConfigError (at the component's location) on a port or timer
  /// name declared twice, a port name that is not a valid topic name, or a
  /// timer period that is not > 0 and finite.
  OutputPortBackend& add_output(const std::string& port, const TypeInfo& type,
                                const QoS& qos) override;
  void add_input(const std::string& port, const TypeInfo& type, const QoS& qos,
                 ErasedHandler handler) override;
  void add_timer(const std::string& name, double period_s, std::function<void()> handler) override;

  /// Ports in declaration order, inputs and outputs together.
  const std::vector<DeclaredPort>& ports() const;
  /// The port named `port`, or null.
  const DeclaredPort* find_port(const std::string& port) const;
  const std::vector<DeclaredTimer>& timers() const;
  void parameters_declared(const std::vector<ParameterDescription>& parameters) override;
  /// The parameters the component declared, with defaults and constraints.
  const std::vector<ParameterDescription>& parameters_described() const;
  const ComponentSpec& spec() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace flisp::core
