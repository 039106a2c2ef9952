#include "core/runtime/component_host.h"

#include <algorithm>
#include <cmath>

#include "core/component_registry.h"
#include "core/runtime/process_clock.h"
#include "core/runtime/process_logger.h"
#include "flisp/msg/health.h"

namespace flisp::core::runtime {

ComponentHost::ComponentHost(const ComponentSpec& spec, TopicBus& bus, const ProcessClock& clock,
                             ProcessLogger& process_logger, ProcessCallbacks callbacks)
    : spec_(spec),
      bus_(bus),
      clock_(clock),
      logger_(std::make_unique<ComponentLogger>(process_logger, spec.name)),
      executor_(spec.name,
                [this, on_failure = std::move(callbacks.on_failure)](const std::string& what) {
                  const std::string failure = describe_failure(what);
                  {
                    std::lock_guard<std::mutex> lock(failure_mutex_);
                    failure_ = failure;
                  }
                  on_failure(spec_.name, failure);
                }),
      on_shutdown_(std::move(callbacks.on_shutdown)) {
  const ComponentTypeEntry* entry = ComponentRegistry::find(spec.type);
  if (entry == nullptr) {
    std::string known;
    for (const auto* e : ComponentRegistry::all()) known += (known.empty() ? "" : ", ") + e->type_name;
    throw ConfigError(spec.where, "component '" + spec.name + "': unknown type '" + spec.type +
                                      "'; registered types: " + known);
  }
  try {
    component_ = entry->factory(*this);
  } catch (const ConfigError&) {
    throw;
  } catch (const std::exception& error) {
    throw ConfigError(spec.where, "component '" + spec.name + "' (" + spec.type +
                                      ") failed to load: " + error.what());
  }
  check_config_keys();
}

void ComponentHost::check_config_keys() const {
  const auto is_port = [this](const std::string& name) {
    return std::any_of(ports_.begin(), ports_.end(),
                       [&](const PortBinding& binding) { return binding.port == name; });
  };
  std::string ports;
  for (const PortBinding& binding : ports_) {
    ports += (ports.empty() ? "" : ", ") + binding.port + (binding.is_input ? " (input)" : " (output)");
  }
  if (ports.empty()) ports = "the component declares no ports";
  else ports = "ports: " + ports;
  // A key naming no port would otherwise be ignored: a remap meant for a port of
  // another version of the component would silently leave its topic unread.
  for (const auto& [port, topic] : spec_.remap) {
    if (!is_port(port)) {
      throw ConfigError(spec_.where, "component '" + spec_.name + "' (" + spec_.type +
                                         "): remap key '" + port + "' (-> '" + topic +
                                         "') is not a port; " + ports);
    }
  }
  for (const auto& [port, qos] : spec_.qos) {
    if (!is_port(port)) {
      throw ConfigError(qos.where, "component '" + spec_.name + "' (" + spec_.type +
                                       "): qos key '" + port + "' is not a port; " + ports);
    }
  }
}

ComponentHost::~ComponentHost() {
  stop();
  component_.reset();
}

const Clock& ComponentHost::clock() const { return clock_; }

std::string ComponentHost::describe_failure(const std::string& what) const {
  const FailedWork& work = executor_.failed_work();
  std::string handler = "start() or stop()";
  if (work.kind == FailedWork::kInput) {
    for (const PortBinding& binding : ports_) {
      if (binding.is_input && binding.input_index == work.index) {
        handler = "input '" + binding.port + "' (topic '" + binding.topic + "') handler";
      }
    }
  } else if (work.kind == FailedWork::kTimer) {
    for (const TimerBinding& timer : timers_) {
      if (timer.index == work.index) handler = "timer '" + timer.name + "'";
    }
  }
  return handler + " threw " + work.exception_type + ": " + what;
}

void ComponentHost::check_new_name(const std::string& name, const char* what) {
  if (std::find(names_.begin(), names_.end(), name) != names_.end()) {
    throw ConfigError(spec_.where, "component '" + spec_.name + "' (" + spec_.type +
                                       ") declares " + what + " '" + name +
                                       "' twice; port and timer names must be unique");
  }
  names_.push_back(name);
}

QoS ComponentHost::with_override(const std::string& port, QoS qos) const {
  auto it = spec_.qos.find(port);
  return it == spec_.qos.end() ? qos : it->second.apply_to(qos);
}

OutputPortBackend& ComponentHost::add_output(const std::string& port, const TypeInfo& type,
                                             const QoS& qos) {
  check_new_name(port, "output");
  PortBinding binding{port, spec_.topic_of(port), &type, false};
  binding.publisher = &bus_.add_publisher(binding.topic, type, with_override(port, qos),
                                          "component '" + spec_.name + "' output '" + port + "'");
  ports_.push_back(binding);
  return *binding.publisher;
}

void ComponentHost::add_input(const std::string& port, const TypeInfo& type, const QoS& qos,
                              ErasedHandler handler) {
  check_new_name(port, "input");
  const QoS effective = with_override(port, qos);
  PortBinding binding{port, spec_.topic_of(port), &type, true};
  binding.input_index = executor_.add_input(effective, std::move(handler));
  const std::size_t index = binding.input_index;
  binding.subscription = &bus_.add_subscriber(
      binding.topic, type, effective, "component '" + spec_.name + "' input '" + port + "'",
      [this, index](const ErasedMessage& message) { executor_.post_message(index, message); });
  ports_.push_back(binding);
}

void ComponentHost::add_timer(const std::string& name, double period_s,
                              std::function<void()> handler) {
  check_new_name(name, "timer");
  if (!(period_s > 0.0) || !std::isfinite(period_s)) {
    throw ConfigError(spec_.where, "component '" + spec_.name + "': timer '" + name +
                                       "' period " + std::to_string(period_s) +
                                       " s must be a positive number of seconds");
  }
  timers_.push_back(TimerBinding{name, seconds_to_ns(period_s), executor_.add_timer(std::move(handler))});
}

void ComponentHost::request_shutdown(const std::string& reason, int exit_status) {
  on_shutdown_(spec_.name, reason, exit_status);
}

void ComponentHost::start() {
  stopped_ = false;
  executor_.start();
  executor_.post_task([this] { component_->start(); });
}

void ComponentHost::stop() {
  if (stopped_) return;
  stopped_ = true;
  // Samples keep arriving (from DDS, or from components not yet stopped):
  // Component::stop() must be the last work, and the wait below must end.
  executor_.close_inputs();
  if (!executor_.failed()) {
    executor_.post_task([this] { component_->stop(); });
    executor_.wait_idle();
  }
  executor_.stop();
}

void ComponentHost::fill_health(msg::ComponentHealth& health, bool shared_memory, double period_s) {
  health.component_name(spec_.name);
  health.component_type(spec_.type);
  health.state(executor_.failed() ? msg::COMPONENT_FAILED
                                  : (stopped_ ? msg::COMPONENT_STOPPED : msg::COMPONENT_RUNNING));
  {
    std::lock_guard<std::mutex> lock(failure_mutex_);
    health.message(failure_);
  }
  const LatencyStats::Summary latency = executor_.handler_latency().take();
  health.handler_calls(executor_.handler_latency().total_count());
  health.handler_time_p50(latency.p50_s);
  health.handler_time_p99(latency.p99_s);
  const double cpu_s = executor_.thread_cpu_seconds();
  health.cpu_fraction(period_s > 0.0 ? (cpu_s - last_cpu_s_) / period_s : 0.0);
  last_cpu_s_ = cpu_s;
  std::vector<msg::PortHealth> ports;
  for (const PortBinding& binding : ports_) {
    msg::PortHealth port;
    port.port(binding.port);
    port.topic(binding.topic);
    port.type_name(binding.type->dds_type_name);
    port.direction(binding.is_input ? msg::PORT_INPUT : msg::PORT_OUTPUT);
    const PortRoute route = binding.is_input ? binding.subscription->route(shared_memory)
                                             : binding.publisher->route(shared_memory);
    if (binding.is_input) {
      const InputCounters& counters = executor_.input_counters(binding.input_index);
      port.messages(counters.received.load());
      port.dropped(counters.dropped.load());
    } else {
      port.messages(binding.publisher->published());
    }
    port.local_peers(route.local_peers);
    port.remote_peers(route.remote_peers);
    port.route(route.route);
    ports.push_back(port);
  }
  health.ports(ports);
}

}  // namespace flisp::core::runtime
