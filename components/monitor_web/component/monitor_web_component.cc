// monitor/web: the ground-station monitor's server (docs/components/monitor_web.md),
// a thin adapter between the bus and the plain libraries of components/monitor_web.
// Each listed topic is read best-effort, keep-latest, depth 1, so however slow
// the monitor or its clients are, the vehicles' writers never wait for it (and
// the DDS side never waits for a client: the web server's queues drop, not
// block). A message is converted to its Foxglove schema only while some
// client subscribes to its channel. The page's inputs (page.*) keep their
// latest values in a MonitorState. The web server's thread answers HTTP (the
// page, /api/state, /api/cloud, /api/health, /api/topics, the login and
// /api/command) and the Foxglove WebSocket on the same port; an accepted
// command is queued there and published as an OperatorCommand on output
// operator_command by the component's timer "commands": outputs are written
// from the component's own executor, so that in lock-step a command goes out
// at a step's time and is counted like any other sample.
#include <chrono>
#include <fstream>
#include <memory>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "components/monitor_web/base64.h"
#include "components/monitor_web/component/monitor_web_params.h"
#include "components/monitor_web/foxglove_convert.h"
#include "components/monitor_web/foxglove_server.h"
#include "components/monitor_web/json_text.h"
#include "components/monitor_web/monitor_state.h"
#include "components/monitor_web/operator_api.h"
#include "components/monitor_web/web_assets.h"
#include "components/monitor_web/topic_rates.h"
#include "components/monitor_web/web_server.h"
#include "core/component.h"
#include "core/component_registry.h"
#include "core/errors.h"
#include "flisp/msg/operator.h"

namespace flisp::monitor_web {
namespace {

// Best-effort and keep-latest: a monitor that falls behind skips messages
// instead of holding back a reliable writer's history on the vehicle.
const core::QoS kMonitorQoS{core::Reliability::kBestEffort, core::Durability::kVolatile, 1,
                            core::WhenBusy::kKeepLatest};
// Log lines come in bursts and each one counts: queued rather than keep-latest
// (still best-effort, so a logging process never waits for the monitor).
const core::QoS kLogQoS{core::Reliability::kBestEffort, core::Durability::kVolatile, 100, core::WhenBusy::kQueue};
// Every process's components report on the one health topic at the same
// moment: queued, or keep-latest would keep only one component of each burst.
const core::QoS kHealthQoS = kLogQoS;

AlarmLimits alarm_limits(const MonitorWebParams& p) {
  AlarmLimits limits;
  limits.link_timeout_s = p.link_timeout_s;
  limits.clock_skew_s = p.clock_skew_s;
  limits.hosts = p.page.link_hosts;
  return limits;
}

double steady_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

msg::OperatorAction to_action(OperatorOrder::Verb verb) {
  switch (verb) {
    case OperatorOrder::Verb::kArm: return msg::OPERATOR_ARM;
    case OperatorOrder::Verb::kDisarm: return msg::OPERATOR_DISARM;
    case OperatorOrder::Verb::kHold: return msg::OPERATOR_HOLD;
    case OperatorOrder::Verb::kResume: return msg::OPERATOR_RESUME;
  }
  return msg::OPERATOR_HOLD;
}

const char* schema_name(TopicKind kind) {
  switch (kind) {
    case TopicKind::kPointCloud: return "foxglove.PointCloud";
    case TopicKind::kPath: return "foxglove.PosesInFrame";
    case TopicKind::kOdometry: return "foxglove.FrameTransform";
    case TopicKind::kUavTrack: return "foxglove.SceneUpdate";
    case TopicKind::kLog: return "foxglove.Log";
    case TopicKind::kDetections: return "foxglove.SceneUpdate";
  }
  return "";
}

WebServerOptions server_options(const MonitorWebParams& p) {
  WebServerOptions o;
  o.bind_address = p.bind;
  o.port = static_cast<uint16_t>(p.port);
  o.max_websocket_clients = p.max_clients;
  o.max_connections = 4 * static_cast<std::size_t>(p.max_clients) + 16;
  o.send_queue_bytes = static_cast<std::size_t>(p.client_queue_mib) << 20;
  o.stall_timeout_s = p.stall_timeout_s;
  o.subprotocols = {foxglove::kSubprotocol};
  return o;
}

class MonitorWeb : public core::Component {
 public:
  explicit MonitorWeb(core::ComponentContext& context)
      : Component(context),
        params_(declare_parameters<MonitorWebParams>()),
        password_hash_(params_.load_password_hash()),
        server_(server_options(params_)),
        foxglove_(server_, "FLISP monitor"),
        state_(alarm_limits(params_)),
        command_out_(declare_output<msg::OperatorCommand>("operator_command")) {
    const std::string schema = base64_encode(foxglove_descriptor_set_bytes());
    for (const TopicSpec& spec : params_.topic_specs()) {
      foxglove::Channel channel;
      channel.topic = spec.topic;
      channel.encoding = "protobuf";
      channel.schema_name = schema_name(spec.kind);
      channel.schema = schema;
      channel.schema_encoding = "protobuf";
      const uint32_t id = foxglove_.add_channel(channel);
      topics_.push_back({spec, id});
      rates_.add_topic(spec.topic);
      declare_topic(spec, id);
    }
    std::set<std::string> declared;
    for (const Offered& t : topics_) declared.insert(t.spec.topic);
    for (const auto& [role, topic] : params_.page_topics()) {
      if (declared.insert(topic).second) declare_page_input(role, topic);
    }
    server_.add_route("/api/health", [this](const HttpRequest&) { return json(health_json()); });
    server_.add_route("/api/topics", [this](const HttpRequest&) { return json(topics_json()); });
    server_.add_route("/api/state", [this](const HttpRequest&) {
      return json(state_.state_json(clock().now_seconds(), steady_now()));
    });
    server_.add_route("/api/cloud", [this](const HttpRequest&) { return json(state_.cloud_json()); });
    for (const WebAsset& asset : web_assets()) server_.add_asset(asset.path, asset.content_type, asset.body);
    add_operator_routes();
    declare_timer("commands", params_.command_period_s, [this] { publish_commands(); });
  }

  void start() override {
    try {
      server_.start();
    } catch (const std::runtime_error& e) {
      throw core::ConfigError({}, "monitor/web: parameter http: " + std::string(e.what()));
    }
    if (!params_.port_file.empty()) {
      std::ofstream(params_.port_file) << server_.port() << "\n";
    }
    log().info("serving http://" + params_.bind + ":" + std::to_string(server_.port()) +
               "/ (the page; login " + (password_hash_.empty() ? "off" : "on") + "), /api/health and /api/topics; Foxglove WebSocket (" + foxglove::kSubprotocol + ") at ws://" +
               params_.bind + ":" + std::to_string(server_.port()) + "/ with " + std::to_string(topics_.size()) +
               " channels");
  }

  void stop() override { server_.stop(); }
  // The server's thread calls into foxglove_ and rates_: it must end before they do.
  ~MonitorWeb() override { server_.stop(); }

 private:
  struct Offered {
    TopicSpec spec;
    uint32_t channel;
  };

  template <class T, class Convert>
  void declare_input_of(const TopicSpec& spec, uint32_t channel, const core::QoS& qos, Convert convert) {
    declare_input<T>(spec.topic, [this, topic = spec.topic, channel, convert](const core::MessagePtr<T>& m) {
      rates_.record(topic);
      page_update(topic, *m);
      if (!foxglove_.has_subscribers(channel)) return;
      try {
        foxglove_.publish(channel, static_cast<uint64_t>(clock().now()), convert(*m));
      } catch (const std::invalid_argument& e) {
        rates_.record_error(topic);
        if (warned_.insert(topic).second) log().warn("topic " + topic + ": not sent to clients: " + e.what());
      }
    }, qos);
  }

  void declare_topic(const TopicSpec& spec, uint32_t channel) {
    switch (spec.kind) {
      case TopicKind::kPointCloud:
        declare_input_of<msg::PointCloud>(spec, channel, kMonitorQoS, [this](const msg::PointCloud& c) {
          return to_foxglove_point_cloud(c, params_.point_budget);
        });
        break;
      case TopicKind::kPath:
        declare_input_of<msg::Path>(spec, channel, kMonitorQoS, to_foxglove_poses_in_frame);
        break;
      case TopicKind::kOdometry:
        declare_input_of<msg::Odometry>(spec, channel, kMonitorQoS, to_foxglove_frame_transform);
        break;
      case TopicKind::kUavTrack:
        declare_input_of<msg::UavTrack>(spec, channel, kMonitorQoS, to_foxglove_uav_track);
        break;
      case TopicKind::kLog:
        declare_input_of<msg::LogRecord>(spec, channel, kLogQoS, to_foxglove_log);
        break;
      case TopicKind::kDetections:
        declare_input_of<msg::Detections>(spec, channel, kMonitorQoS, to_foxglove_detections);
        break;
    }
  }

  // The page's inputs that are not Foxglove channels too.
  template <class T>
  void declare_page_input_of(const std::string& topic, const core::QoS& qos) {
    declare_input<T>(topic, [this, topic](const core::MessagePtr<T>& m) { page_update(topic, *m); }, qos);
  }

  void declare_page_input(const std::string& role, const std::string& topic) {
    if (role == "cloud") declare_page_input_of<msg::PointCloud>(topic, kMonitorQoS);
    else if (role == "ugv_pose" || role == "uav_pose") declare_page_input_of<msg::Odometry>(topic, kMonitorQoS);
    else if (role == "ugv_path" || role == "uav_path") declare_page_input_of<msg::Path>(topic, kMonitorQoS);
    else if (role == "planner_status") declare_page_input_of<msg::PlannerStatus>(topic, kMonitorQoS);
    else if (role == "gimbal") declare_page_input_of<msg::GimbalState>(topic, kMonitorQoS);
    else if (role == "uav_track") declare_page_input_of<msg::UavTrack>(topic, kMonitorQoS);
    else if (role == "uav_setpoint") declare_page_input_of<msg::VelocitySetpoint>(topic, kMonitorQoS);
    else if (role == "progress") declare_page_input_of<msg::TunnelProgress>(topic, kMonitorQoS);
    else if (role == "health") declare_page_input_of<msg::ComponentHealth>(topic, kHealthQoS);
    else if (role == "ugv_detections" || role == "uav_detections") declare_page_input_of<msg::Detections>(topic, kMonitorQoS);
  }

  // One update per role the topic has (validate() made their types agree).
  void page_update(const std::string& topic, const msg::PointCloud& m) {
    if (topic != params_.page.cloud) return;
    try {
      state_.set_cloud(m, params_.page.cloud_points);
    } catch (const std::invalid_argument& e) {
      if (warned_.insert("page:" + topic).second) log().warn("topic " + topic + ": not shown on the page: " + e.what());
    }
  }
  void page_update(const std::string& topic, const msg::Odometry& m) {
    if (topic == params_.page.ugv_pose) state_.set_pose(Vehicle::kUgv, m);
    if (topic == params_.page.uav_pose) state_.set_pose(Vehicle::kUav, m);
  }
  void page_update(const std::string& topic, const msg::Path& m) {
    if (topic == params_.page.ugv_path) state_.set_path(Vehicle::kUgv, m);
    if (topic == params_.page.uav_path) state_.set_path(Vehicle::kUav, m);
  }
  void page_update(const std::string& topic, const msg::UavTrack& m) {
    if (topic == params_.page.uav_track) state_.set_track(m);
  }
  void page_update(const std::string& topic, const msg::Detections& m) {
    if (topic == params_.page.ugv_detections) state_.set_detections(Vehicle::kUgv, m);
    if (topic == params_.page.uav_detections) state_.set_detections(Vehicle::kUav, m);
  }
  void page_update(const std::string&, const msg::LogRecord&) {}
  void page_update(const std::string&, const msg::PlannerStatus& m) { state_.set_planner_status(m); }
  void page_update(const std::string&, const msg::GimbalState& m) { state_.set_gimbal(m); }
  void page_update(const std::string&, const msg::VelocitySetpoint& m) { state_.set_uav_setpoint(m); }
  void page_update(const std::string&, const msg::TunnelProgress& m) { state_.set_progress(m); }
  void page_update(const std::string&, const msg::ComponentHealth& m) {
    state_.set_health(m, clock().now_seconds(), steady_now());
  }

  void add_operator_routes() {
    if (password_hash_.empty()) {
      const auto no_login = [](const HttpRequest&) {
        HttpResponse r;
        r.status = 503;
        r.content_type = "application/json";
        r.body = "{\"error\":\"no login configured (parameter auth.password_hash): commands are off\"}";
        return r;
      };
      for (const char* path : {"/api/login", "/api/logout", "/api/command"}) server_.add_post_route(path, no_login);
      server_.add_route("/api/session", no_login);
      return;
    }
    OperatorApiOptions options;
    options.password = parse_password_hash(password_hash_);
    options.session_s = params_.session_s;
    options.max_failed_logins = params_.max_failed_logins;
    options.failed_login_window_s = params_.failed_login_window_s;
    operator_api_ = std::make_unique<OperatorApi>(options, [this](const OperatorOrder& order) { queue(order); });
    server_.add_post_route("/api/login", [this](const HttpRequest& r) { return operator_api_->login(r); });
    server_.add_post_route("/api/logout", [this](const HttpRequest& r) { return operator_api_->logout(r); });
    server_.add_post_route("/api/command", [this](const HttpRequest& r) { return operator_api_->command(r); });
    server_.add_route("/api/session", [this](const HttpRequest& r) { return operator_api_->session(r); });
  }

  // The web server's thread: the order waits for publish_commands().
  void queue(const OperatorOrder& order) {
    std::lock_guard<std::mutex> lock(orders_mutex_);
    orders_.push_back(order);
  }

  // Timer "commands", on the component's executor.
  void publish_commands() {
    std::vector<OperatorOrder> orders;
    {
      std::lock_guard<std::mutex> lock(orders_mutex_);
      orders.swap(orders_);
    }
    for (const OperatorOrder& order : orders) send(order);
  }

  void send(const OperatorOrder& order) {
    msg::OperatorCommand command;
    command.header().stamp(core::to_msg_time(clock().now()));
    command.target(order.target);
    command.action(to_action(order.verb));
    command.source("monitor:" + order.user);
    command.reason(order.reason);
    command_out_.publish(command);
    log().info("operator " + order.user + ": " + order.action + " (target '" + order.target + "'): " + order.reason);
  }

  static HttpResponse json(std::string body) {
    HttpResponse r;
    r.content_type = "application/json";
    r.body = std::move(body);
    return r;
  }

  std::string health_json() const {
    const WebServerStats s = server_.stats();
    std::string out = "{\"clients\":" + std::to_string(foxglove_.client_count()) +
                      ",\"subscriptions\":" + std::to_string(foxglove_.subscription_count()) +
                      ",\"server\":{\"connections_accepted\":" + std::to_string(s.connections_accepted) +
                      ",\"connections_refused\":" + std::to_string(s.connections_refused) +
                      ",\"open_connections\":" + std::to_string(s.open_connections) +
                      ",\"http_requests\":" + std::to_string(s.http_requests) +
                      ",\"bad_requests\":" + std::to_string(s.bad_requests) +
                      ",\"websocket_protocol_errors\":" + std::to_string(s.websocket_protocol_errors) +
                      ",\"slow_clients_dropped\":" + std::to_string(s.slow_clients_dropped) +
                      ",\"idle_connections_closed\":" + std::to_string(s.idle_connections_closed) +
                      ",\"data_messages_dropped\":" + std::to_string(s.data_messages_dropped) + "},\"topics\":[";
    const std::vector<TopicRate> rates = rates_.snapshot();
    for (std::size_t i = 0; i < rates.size(); ++i) {
      const TopicRate& r = rates[i];
      out += std::string(i ? "," : "") + "{\"topic\":" + json_quote(r.topic) +
             ",\"messages\":" + std::to_string(r.messages) + ",\"rate_hz\":" + json_number(r.rate_hz) +
             ",\"last_age_s\":" + (r.last_age_s < 0 ? std::string("null") : json_number(r.last_age_s)) +
             ",\"conversion_errors\":" + std::to_string(r.conversion_errors) + "}";
    }
    return out + "]}";
  }

  std::string topics_json() const {
    std::string out = "{\"topics\":[";
    for (std::size_t i = 0; i < topics_.size(); ++i) {
      const Offered& t = topics_[i];
      out += std::string(i ? "," : "") + "{\"topic\":" + json_quote(t.spec.topic) +
             ",\"kind\":" + json_quote(to_string(t.spec.kind)) +
             ",\"schema_name\":" + json_quote(schema_name(t.spec.kind)) +
             ",\"channel_id\":" + std::to_string(t.channel) + "}";
    }
    return out + "]}";
  }

  MonitorWebParams params_;
  std::string password_hash_;  // auth.password_hash, or read from auth.password_hash_file
  WebServer server_;
  foxglove::FoxgloveServer foxglove_;
  std::vector<Offered> topics_;
  TopicRates rates_;
  MonitorState state_;
  core::Output<msg::OperatorCommand> command_out_;
  std::unique_ptr<OperatorApi> operator_api_;  // null without auth.password_hash
  std::mutex orders_mutex_;
  std::vector<OperatorOrder> orders_;  // accepted, not yet published (under orders_mutex_)
  std::set<std::string> warned_;  // topics whose conversion failed once (executor thread only)
};

}  // namespace

FLISP_REGISTER_COMPONENT("monitor/web", MonitorWeb,
                         "the ground-station monitor: its web page (/, /api/state, login, operator commands), "
                         "/api/health, /api/topics and the Foxglove WebSocket (foxglove.websocket.v1)")

}  // namespace flisp::monitor_web
