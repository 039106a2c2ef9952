// One loaded component with everything the runtime keeps for it: its context
// (declared ports and timers), its executor, and its health counters.
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/component.h"
#include "core/deployment.h"
#include "core/runtime/executor.h"
#include "core/runtime/topic_bus.h"

namespace flisp::msg {
class ComponentHealth;
}

namespace flisp::core::runtime {

class ProcessClock;
class ProcessLogger;

class ComponentHost : public ComponentContext {
 public:
  /// What the host tells its process; both may be called from any thread.
  struct ProcessCallbacks {
    /// One of the component's handlers threw; `what` says which and what
    /// (ComponentHost::describe_failure).
    std::function<void(const std::string& component, const std::string& what)> on_failure;
    /// The component asked to end the process (Component::request_shutdown).
    std::function<void(const std::string& component, const std::string& reason, int exit_status)>
        on_shutdown;
  };

  /// Creates the component of `spec` (declaring its ports on `bus`); throws
  /// ConfigError for an unknown type, bad parameters or bad declarations.
  ComponentHost(const ComponentSpec& spec, TopicBus& bus, const ProcessClock& clock,
                ProcessLogger& process_logger, ProcessCallbacks callbacks);
  ~ComponentHost() override;

  // ComponentContext
  const std::string& instance_name() const override { return spec_.name; }
  const std::string& type_name() const override { return spec_.type; }
  const ParameterTree* parameters() const override { return &spec_.parameters; }
  Logger& logger() override { return *logger_; }
  const Clock& clock() const override;
  OutputPortBackend& add_output(const std::string& port, const TypeInfo& type,
                                const QoS& qos) override;
  void add_input(const std::string& port, const TypeInfo& type, const QoS& qos,
                 ErasedHandler handler) override;
  void add_timer(const std::string& name, double period_s, std::function<void()> handler) override;
  void request_shutdown(const std::string& reason, int exit_status) override;

  /// Timers as (period, index) for the scheduler.
  struct TimerBinding {
    std::string name;
    TimeNs period_ns;
    std::size_t index;
  };
  const std::vector<TimerBinding>& timers() const { return timers_; }
  Executor& executor() { return executor_; }

  /// Starts the executor and runs Component::start() on it.
  void start();
  /// Runs Component::stop() on the executor, then stops it.
  void stop();
  bool failed() const { return executor_.failed(); }

  /// Fills a health message for this component (ports, counters, timings).
  void fill_health(msg::ComponentHealth& health, bool shared_memory, double period_s);

 private:
  struct PortBinding {
    std::string port;
    std::string topic;
    const TypeInfo* type;
    bool is_input;
    TopicPublisher* publisher = nullptr;       // outputs
    TopicSubscription* subscription = nullptr;  // inputs
    std::size_t input_index = 0;               // inputs: executor slot
  };
  void check_new_name(const std::string& name, const char* what);
  /// After the component declared its ports: every remap and qos key of the
  /// deployment names one (as `flisp check` requires), else ConfigError.
  void check_config_keys() const;
  QoS with_override(const std::string& port, QoS qos) const;
  /// "input 'cloud' (topic 'os/points') handler threw std::runtime_error: WHAT".
  std::string describe_failure(const std::string& what) const;

  ComponentSpec spec_;
  TopicBus& bus_;
  const ProcessClock& clock_;
  std::unique_ptr<Logger> logger_;
  Executor executor_;
  std::vector<PortBinding> ports_;
  std::vector<TimerBinding> timers_;
  std::vector<std::string> names_;
  std::function<void(const std::string&, const std::string&, int)> on_shutdown_;
  std::unique_ptr<Component> component_;
  bool stopped_ = true;
  std::mutex failure_mutex_;
  std::string failure_;  // what the failing handler threw
  double last_cpu_s_ = 0.0;
};

}  // namespace flisp::core::runtime
