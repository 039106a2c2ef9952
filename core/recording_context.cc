#include "core/recording_context.h"

#include <cmath>
#include <iostream>
#include <utility>

namespace flisp::core {

namespace {

class StderrLogger : public Logger {
 public:
  explicit StderrLogger(std::string instance) : instance_(std::move(instance)) {}
  void log(LogLevel level, const std::string& text) override {
    std::cerr << "[" << to_string(level) << "] " << instance_ << ": " << text << "\n";
  }

 private:
  std::string instance_;
};

class ZeroClock : public Clock {
 public:
  explicit ZeroClock(ClockMode mode) : mode_(mode) {}
  TimeNs now() const override { return 0; }
  ClockMode mode() const override { return mode_; }

 private:
  ClockMode mode_;
};

class DroppingOutput : public OutputPortBackend {
 public:
  void publish(const ErasedMessage&) override {}
};

}  // namespace

struct RecordingContext::Impl {
  ComponentSpec spec;
  StderrLogger logger;
  ZeroClock clock;
  DroppingOutput output;  // shared by every output port
  std::vector<DeclaredPort> ports;
  std::vector<DeclaredTimer> timers;
  std::vector<ParameterDescription> parameters;

  [[noreturn]] void fail(const std::string& message) const {
    throw ConfigError(spec.where, "component '" + spec.name + "' (" + spec.type + "): " + message);
  }

  void add_port(const std::string& port, const TypeInfo& type, const QoS& qos, bool is_input,
                ErasedHandler handler) {
    if (!is_valid_topic_name(port)) {
      fail("port name '" + port +
           "' is not a valid topic name (letters, digits, '_' and '/', no leading, trailing or "
           "double '/')");
    }
    for (const DeclaredPort& existing : ports) {
      if (existing.port == port) fail("port '" + port + "' is declared twice");
    }
    const auto override_it = spec.qos.find(port);
    const QoS effective = override_it == spec.qos.end() ? qos : override_it->second.apply_to(qos);
    ports.push_back({port, spec.topic_of(port), &type, effective, is_input, std::move(handler)});
  }
};

RecordingContext::RecordingContext(const ComponentSpec& spec, ClockMode clock_mode)
    : impl_(new Impl{spec, StderrLogger(spec.name), ZeroClock(clock_mode), {}, {}, {}, {}}) {}

RecordingContext::~RecordingContext() = default;

const std::string& RecordingContext::instance_name() const { return impl_->spec.name; }
const std::string& RecordingContext::type_name() const { return impl_->spec.type; }
const ParameterTree* RecordingContext::parameters() const { return &impl_->spec.parameters; }
Logger& RecordingContext::logger() { return impl_->logger; }
const Clock& RecordingContext::clock() const { return impl_->clock; }

OutputPortBackend& RecordingContext::add_output(const std::string& port, const TypeInfo& type,
                                                const QoS& qos) {
  impl_->add_port(port, type, qos, false, nullptr);
  return impl_->output;
}

void RecordingContext::add_input(const std::string& port, const TypeInfo& type, const QoS& qos,
                                 ErasedHandler handler) {
  impl_->add_port(port, type, qos, true, std::move(handler));
}

void RecordingContext::add_timer(const std::string& name, double period_s,
                                 std::function<void()> handler) {
  for (const DeclaredTimer& existing : impl_->timers) {
    if (existing.name == name) impl_->fail("timer '" + name + "' is declared twice");
  }
  if (!(std::isfinite(period_s) && period_s > 0.0)) {
    impl_->fail("timer '" + name + "' period_s = " + std::to_string(period_s) +
                ": must be > 0 and finite");
  }
  impl_->timers.push_back({name, period_s, std::move(handler)});
}

const std::vector<DeclaredPort>& RecordingContext::ports() const { return impl_->ports; }

const DeclaredPort* RecordingContext::find_port(const std::string& port) const {
  for (const DeclaredPort& declared : impl_->ports) {
    if (declared.port == port) return &declared;
  }
  return nullptr;
}

const std::vector<DeclaredTimer>& RecordingContext::timers() const { return impl_->timers; }

const ComponentSpec& RecordingContext::spec() const { return impl_->spec; }

}  // namespace flisp::core

namespace flisp::core {

void RecordingContext::parameters_declared(const std::vector<ParameterDescription>& parameters) {
  impl_->parameters = parameters;
}

const std::vector<ParameterDescription>& RecordingContext::parameters_described() const {
  return impl_->parameters;
}

}  // namespace flisp::core
