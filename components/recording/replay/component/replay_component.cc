// recording/replay: publishes a recording's topics as typed messages, so a
// deployment replaces a live sensor (or the simulator) by a replay through
// config. One output port per played topic, named after it (renames apply),
// typed by its recorded DDS type name; each message is deserialized from its
// recorded CDR into the generated class, so subscribers in this process get it
// without serialisation, others through DDS. Timing: components/recording/
// replay/player.h on this component's clock, polled by a timer, so in
// simulated or lock-step time the replay follows the simulated clock.
// docs/components/replay.md.
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "components/recording/replay/cdr_deserializer.h"
#include "components/recording/replay/component/replay_params.h"
#include "components/recording/replay/open_recording.h"
#include "components/recording/replay/player.h"
#include "components/recording/replay/typed_topics.h"
#include "core/component.h"
#include "core/component_registry.h"

namespace flisp::recording::replay {

namespace {

// Reliable, so that reliable inputs connect; a few samples of history for
// readers in other processes (deployments override per port with qos:).
const core::QoS kOutputQoS{core::Reliability::kReliable, core::Durability::kVolatile, 10,
                           core::WhenBusy::kKeepLatest};

}  // namespace

class ReplayComponent : public core::Component {
 public:
  explicit ReplayComponent(core::ComponentContext& context)
      : Component(context), params_(declare_parameters<ReplayParams>()) {
    const std::vector<DeclaredOutput> declared = params_.declared_outputs();
    if (std::filesystem::exists(params_.file)) {
      open_recording_file();
      for (const TypedTopic& topic : played_) add_port(topic.played.name, *topic.type);
    } else if (!declared.empty()) {
      for (const DeclaredOutput& output : declared) {
        add_port(output.topic, core::type_info_by_name(output.idl_name));
      }
      log().info("recording '" + params_.file +
                 "' does not exist yet: ports declared from outputs; the file is checked when the "
                 "replay starts");
    } else {
      throw std::runtime_error("recording '" + params_.file +
                               "' does not exist (its topics give the output ports; to check a "
                               "deployment before recording, declare them with outputs)");
    }
    declare_timer("play", params_.period_s, [this] { play(); });
  }

  void start() override {
    if (!player_) open_recording_file();
  }

 private:
  struct Port {
    core::OutputPortBackend* backend;
    std::unique_ptr<CdrDeserializer> deserializer;
  };

  void add_port(const std::string& name, const core::TypeInfo& type) {
    ports_.push_back({&context().add_output(name, type, kOutputQoS), std::make_unique<CdrDeserializer>(type)});
  }

  // Opens the file, selects and types its topics, and maps them onto the
  // ports (declared from them, or from outputs, which typed_topics() enforces).
  void open_recording_file() {
    source_ = open_recording(params_.file);
    played_ = typed_topics(source_->topics(), params_.filter(), params_.declared_outputs());
    std::vector<PlayedTopic> topics;
    for (const TypedTopic& topic : played_) topics.push_back(topic.played);
    player_ = std::make_unique<Player>(*source_, std::move(topics), params_.player_options(), clock());
  }

  // Ports are in played_'s order: declared from it, or from outputs in the
  // order typed_topics() keeps.
  void play() {
    for (;;) {
      const PollResult result = player_->poll(message_);
      if (result.state == PlayerState::kMessage) {
        publish(ports_.at(message_.output));
        continue;
      }
      if (result.state == PlayerState::kFinished) finish();
      return;
    }
  }

  void publish(Port& port) {
    core::ErasedMessage typed;
    try {
      typed = port.deserializer->deserialize(message_.message.data);
    } catch (const std::runtime_error& error) {
      throw std::runtime_error("recording '" + params_.file + "', topic '" +
                               played_.at(message_.output).played.recorded.topic +
                               "', message at log time " + std::to_string(message_.message.log_time_ns) +
                               " ns: " + error.what());
    }
    port.backend->publish(typed);
  }

  // Called on every timer tick once the player is done.
  void finish() {
    if (!finished_at_ns_) {
      finished_at_ns_ = clock().now();
      log().info(summary());
    }
    if (params_.at_end == "stop" && !shutdown_requested_ &&
        clock().now() - *finished_at_ns_ >= core::seconds_to_ns(params_.stop_delay_s)) {
      shutdown_requested_ = true;
      request_shutdown(summary(), 0);
    }
  }

  std::string summary() const {
    return "replayed '" + params_.file + "': " + std::to_string(player_->status().messages) + " messages";
  }

  ReplayParams params_;
  std::vector<Port> ports_;
  std::unique_ptr<MessageSource> source_;
  std::vector<TypedTopic> played_;
  std::unique_ptr<Player> player_;
  PlayedMessage message_;
  std::optional<core::TimeNs> finished_at_ns_;
  bool shutdown_requested_ = false;
};

}  // namespace flisp::recording::replay

FLISP_REGISTER_COMPONENT("recording/replay", flisp::recording::replay::ReplayComponent,
                         "publishes a recording's topics as typed messages at their recorded timing")
