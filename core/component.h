// The component: a class with typed inputs, outputs, parameters and timers,
// declared in one place (its constructor), loaded by name from a deployment.
//
//   class CloudCounter : public flisp::core::Component {
//    public:
//     explicit CloudCounter(flisp::core::ComponentContext& context)
//         : Component(context), params_(declare_parameters<Params>()) {
//       count_out_ = declare_output<flisp::msg::Log>("count");
//       declare_input<flisp::msg::PointCloud>(
//           "cloud", [this](const MessagePtr<flisp::msg::PointCloud>& cloud) { ... });
//       declare_timer("report", params_.report_period_s, [this] { ... });
//     }
//   };
//   FLISP_REGISTER_COMPONENT("demo/cloud_counter", CloudCounter,
//                            "counts the points of each cloud")
//
// Handlers and timers of one component never run concurrently (each component
// has its own executor), so a component needs no locks for its own state.
// Messages are shared, immutable: in one process they are delivered without
// serialisation or copy; between processes through Fast DDS.
//
// A component whose job is done ends its process with request_shutdown(reason,
// exit_status): the process stops every component in order and exits with that
// status, and `flisp launch` counts it as finished (docs/launch.md).
#pragma once

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/clock.h"
#include "core/input_sync.h"
#include "core/logger.h"
#include "core/parameters.h"
#include "core/qos.h"
#include "core/type_info.h"

namespace flisp::core {

template <class T>
using MessagePtr = std::shared_ptr<const T>;

/// Exit statuses of a process that a component ended (request_shutdown): 0 when
/// its job is done, kFirstFailedFinishStatus..kLastFailedFinishStatus when it is
/// over but failed (each component documents its own). `flisp launch` never
/// restarts a process that exited with one of them.
constexpr int kFirstFailedFinishStatus = 80;
constexpr int kLastFailedFinishStatus = 99;
constexpr bool is_finish_status(int status) {
  return status == 0 || (status >= kFirstFailedFinishStatus && status <= kLastFailedFinishStatus);
}

using ErasedMessage = std::shared_ptr<const void>;
using ErasedHandler = std::function<void(const ErasedMessage&)>;

/// The runtime's side of an output port.
class OutputPortBackend {
 public:
  virtual ~OutputPortBackend() = default;
  virtual void publish(const ErasedMessage& message) = 0;
};

/// What a component is given by whoever loads it (the process runtime, the
/// `flisp check` dry run, or a test harness).
class ComponentContext {
 public:
  virtual ~ComponentContext() = default;
  virtual const std::string& instance_name() const = 0;
  virtual const std::string& type_name() const = 0;
  /// This instance's parameters from the deployment (null: defaults only).
  virtual const ParameterTree* parameters() const = 0;
  virtual Logger& logger() = 0;
  virtual const Clock& clock() const = 0;

  /// Declarations; each throws ConfigError on a duplicate port or timer name.
  virtual OutputPortBackend& add_output(const std::string& port, const TypeInfo& type,
                                        const QoS& qos) = 0;
  virtual void add_input(const std::string& port, const TypeInfo& type, const QoS& qos,
                         ErasedHandler handler) = 0;
  virtual void add_timer(const std::string& name, double period_s,
                         std::function<void()> handler) = 0;
  /// The component's parameter declarations, for `flisp component describe`.
  virtual void parameters_declared(const std::vector<ParameterDescription>& /*parameters*/) {}
  /// Ends the process with `exit_status` (checked by Component::request_shutdown).
  /// Contexts that run no process (flisp check's dry run) throw std::logic_error.
  virtual void request_shutdown(const std::string& reason, int exit_status) {
    throw std::logic_error("component '" + instance_name() + "' asked to end its process (" +
                           reason + ", exit status " + std::to_string(exit_status) +
                           ") in a context that runs no process");
  }
};

namespace detail {
template <class T, class = void>
struct has_header : std::false_type {};
template <class T>
struct has_header<T, std::void_t<decltype(std::declval<T&>().header().seq())>> : std::true_type {};
}  // namespace detail

/// A typed output port. Messages with a header get header.seq numbered per
/// port (0, 1, 2, ...) so readers can count gaps.
template <class T>
class Output {
 public:
  Output() = default;
  void publish(T message) {
    if constexpr (detail::has_header<T>::value) message.header().seq(next_seq_++);
    backend_->publish(std::make_shared<const T>(std::move(message)));
  }
  bool bound() const { return backend_ != nullptr; }

 private:
  friend class Component;
  explicit Output(OutputPortBackend* backend) : backend_(backend) {}
  OutputPortBackend* backend_ = nullptr;
  uint32_t next_seq_ = 0;
};

class Component {
 public:
  explicit Component(ComponentContext& context) : context_(context) {}
  virtual ~Component() = default;
  Component(const Component&) = delete;
  Component& operator=(const Component&) = delete;

  /// Lifecycle, after every component of the process is constructed (configured):
  /// start() before the first message or timer, stop() after the last.
  virtual void start() {}
  virtual void stop() {}

  const std::string& name() const { return context_.instance_name(); }

 protected:
  template <class P>
  P declare_parameters() {
    std::vector<ParameterDescription> descriptions;
    struct Report {  // reports the declarations whether or not reading throws
      ComponentContext& context;
      std::vector<ParameterDescription>& descriptions;
      ~Report() { context.parameters_declared(descriptions); }
    } report{context_, descriptions};
    return read_parameters<P>(context_.parameters(),
                              "component '" + name() + "' (" + context_.type_name() + ")",
                              &descriptions);
  }

  template <class T>
  Output<T> declare_output(const std::string& port, const QoS& qos = {}) {
    return Output<T>(&context_.add_output(port, type_info<T>(), qos));
  }

  template <class T>
  void declare_input(const std::string& port, std::function<void(const MessagePtr<T>&)> handler,
                     const QoS& qos = {}) {
    context_.add_input(port, type_info<T>(), qos,
                       [handler = std::move(handler)](const ErasedMessage& message) {
                         handler(std::static_pointer_cast<const T>(message));
                       });
  }

  /// Approximate-time synchronisation: `handler(primary, secondary)` for each
  /// primary message with the secondary message nearest in stamp, within
  /// `tolerance_s` (see NearestStampSync). Returns the synchroniser, whose
  /// unmatched() counts primaries dropped for lack of a close secondary.
  template <class Primary, class Secondary>
  std::shared_ptr<NearestStampSync<Primary, Secondary>> declare_synchronized_inputs(
      const std::string& primary_port, const std::string& secondary_port, double tolerance_s,
      std::function<void(const MessagePtr<Primary>&, const MessagePtr<Secondary>&)> handler,
      const QoS& primary_qos = {}, const QoS& secondary_qos = kSecondaryQoS) {
    auto sync = std::make_shared<NearestStampSync<Primary, Secondary>>(
        seconds_to_ns(tolerance_s), secondary_qos.depth, primary_qos.depth, std::move(handler));
    declare_input<Primary>(
        primary_port, [sync](const MessagePtr<Primary>& m) { sync->add_primary(m); }, primary_qos);
    declare_input<Secondary>(
        secondary_port, [sync](const MessagePtr<Secondary>& m) { sync->add_secondary(m); },
        secondary_qos);
    return sync;
  }

  /// `handler(a, b)` with the latest message of each input whenever either
  /// arrives, once both have delivered one.
  template <class A, class B>
  void declare_latest_of_each(const std::string& port_a, const std::string& port_b,
                              std::function<void(const MessagePtr<A>&, const MessagePtr<B>&)> handler,
                              const QoS& qos_a = {}, const QoS& qos_b = {}) {
    auto latest = std::make_shared<LatestOfEach<A, B>>(std::move(handler));
    declare_input<A>(port_a, [latest](const MessagePtr<A>& m) { latest->template set<0>(m); }, qos_a);
    declare_input<B>(port_b, [latest](const MessagePtr<B>& m) { latest->template set<1>(m); }, qos_b);
  }

  /// Secondary inputs of synchronisers queue (no message may be skipped) and
  /// keep two seconds of a 100 Hz stream.
  static constexpr QoS kSecondaryQoS{Reliability::kReliable, Durability::kVolatile, 200,
                                     WhenBusy::kQueue};

  void declare_timer(const std::string& name, double period_s, std::function<void()> handler) {
    context_.add_timer(name, period_s, std::move(handler));
  }

  /// Ends this process: after the handlers in progress, the process stops all its
  /// components in declaration order (each gets its stop(), so it can write its
  /// results) and exits with `exit_status`; `flisp run` returns it and `flisp
  /// launch` does not restart the process. `exit_status` must satisfy
  /// is_finish_status() (0, or 80..99 for a failure), else std::invalid_argument.
  /// Thread-safe: callable from handlers, timers, start() and other threads. The
  /// first request decides the status; later ones are logged and ignored.
  /// Messages and timers may still arrive until stop().
  void request_shutdown(const std::string& reason, int exit_status) {
    if (!is_finish_status(exit_status)) {
      throw std::invalid_argument(
          "request_shutdown(\"" + reason + "\", " + std::to_string(exit_status) +
          "): the exit status must be 0 (done) or " + std::to_string(kFirstFailedFinishStatus) +
          ".." + std::to_string(kLastFailedFinishStatus) +
          " (done, failed); other statuses mean a crash to flisp launch");
    }
    context_.request_shutdown(reason, exit_status);
  }

  Logger& log() { return context_.logger(); }
  const Clock& clock() const { return context_.clock(); }
  ComponentContext& context() { return context_; }

 private:
  ComponentContext& context_;
};

}  // namespace flisp::core
