#include "components/monitor_web/component/monitor_web_params.h"

#include <fstream>
#include <map>
#include <set>
#include <stdexcept>

#include "components/monitor_web/password_hash.h"
#include "core/deployment.h"
#include "core/errors.h"

namespace flisp::monitor_web {
namespace {

bool parse_kind(const std::string& text, TopicKind& kind) {
  for (const TopicKind k : {TopicKind::kPointCloud, TopicKind::kPath, TopicKind::kOdometry, TopicKind::kUavTrack,
                            TopicKind::kLog, TopicKind::kDetections}) {
    if (text == to_string(k)) {
      kind = k;
      return true;
    }
  }
  return false;
}

}  // namespace

const char* to_string(TopicKind kind) {
  switch (kind) {
    case TopicKind::kPointCloud: return "point_cloud";
    case TopicKind::kPath: return "path";
    case TopicKind::kOdometry: return "odometry";
    case TopicKind::kUavTrack: return "uav_track";
    case TopicKind::kLog: return "log";
    case TopicKind::kDetections: return "detections";
  }
  return "";
}

void MonitorWebParams::declare(core::ParameterDeclaration& d) {
  d.field("http.port", port, "TCP port of the web server and the Foxglove WebSocket (0: any free port, logged)")
      .range(0, 65535);
  d.field("http.bind", bind,
          "IPv4 address to listen on: 127.0.0.1 this host only; 0.0.0.0 every interface (the "
          "ground-station network)")
      .non_empty();
  d.field("http.port_file", port_file, "file the bound port is written to once listening (\"\": none)");
  d.field("topics", topics,
          "bus topics offered, each \"kind:topic\" with kind point_cloud, path, odometry, uav_track, log or "
          "detections");
  d.field("max_clients", max_clients, "WebSocket clients at once; more get HTTP 503").range(1, 64);
  d.field("point_budget", point_budget, "points per cloud sent to clients (evenly kept; 0: all)")
      .range(0, 10000000);
  d.field("client_queue_mib", client_queue_mib,
          "send queue per client [MiB]; past it the oldest data messages are dropped")
      .range(1, 1024);
  d.field("stall_timeout_s", stall_timeout_s,
          "a client that reads nothing for this long while data waits is disconnected [s]")
      .range(0.1, 3600.0);
  d.field("page.cloud", page.cloud, "point cloud shown (downsampled) in the top-down, 3D and cross-section views");
  d.field("page.ugv_pose", page.ugv_pose, "Odometry of the UGV (its pose and driven trajectory)");
  d.field("page.uav_pose", page.uav_pose, "Odometry of the UAV");
  d.field("page.ugv_path", page.ugv_path, "Path planned for the UGV");
  d.field("page.uav_path", page.uav_path, "Path planned for the UAV");
  d.field("page.planner_status", page.planner_status, "PlannerStatus of the UGV's planner (state, latency)");
  d.field("page.gimbal", page.gimbal, "GimbalState of the UGV's gimbal");
  d.field("page.uav_track", page.uav_track, "UavTrack: the UAV as the UGV tracks it");
  d.field("page.uav_setpoint", page.uav_setpoint, "VelocitySetpoint to the UAV (its hold flag)");
  d.field("page.progress", page.progress, "TunnelProgress of the UGV (mission progress)");
  d.field("page.ugv_detections", page.ugv_detections, "Detections of the UGV's planner (obstacles on its path)");
  d.field("page.uav_detections", page.uav_detections, "Detections of the UAV's planner (sluice-gate lintels)");
  d.field("page.health", page.health, "the framework's ComponentHealth topic");
  d.field("page.cloud_points", page.cloud_points, "points of the cloud sent to the page").range(1, 100000);
  d.field("page.link_hosts", page.link_hosts, "hosts whose health stream is shown as the link to them");
  d.field("alarms.link_timeout_s", link_timeout_s, "a host's health silent this long: link lost [s]").range(0.1, 3600.0);
  d.field("alarms.clock_skew_s", clock_skew_s, "|health stamp - receive time| above this: clock skew [s]")
      .range(0.001, 3600.0);
  d.field("auth.password_hash", password_hash,
          "the operators' password as pbkdf2-sha256$<iterations>$<salt base64>$<key base64> (\"\": no login, "
          "no commands)");
  d.field("auth.password_hash_file", password_hash_file,
          "file holding auth.password_hash (one line; \"\": none), instead of the hash itself");
  d.field("auth.session_s", session_s, "a login's session lasts this long [s]").range(1.0, 86400.0 * 7);
  d.field("auth.max_failed_logins", max_failed_logins, "failed logins within the window before logins are refused")
      .range(1, 1000);
  d.field("auth.failed_login_window_s", failed_login_window_s, "window of the failed-login limit [s]")
      .range(1.0, 86400.0);
  d.field("command_period_s", command_period_s,
          "accepted operator commands are published by a timer of this period [s]")
      .range(0.001, 1.0);
}

std::vector<std::pair<std::string, std::string>> MonitorWebParams::page_topics() const {
  std::vector<std::pair<std::string, std::string>> all = {
      {"cloud", page.cloud},           {"ugv_pose", page.ugv_pose},         {"uav_pose", page.uav_pose},
      {"ugv_path", page.ugv_path},     {"uav_path", page.uav_path},         {"planner_status", page.planner_status},
      {"gimbal", page.gimbal},         {"uav_track", page.uav_track},       {"uav_setpoint", page.uav_setpoint},
      {"progress", page.progress},     {"health", page.health},             {"ugv_detections", page.ugv_detections},
      {"uav_detections", page.uav_detections}};
  std::vector<std::pair<std::string, std::string>> set;
  for (auto& role : all) {
    if (!role.second.empty()) set.push_back(std::move(role));
  }
  return set;
}

std::string MonitorWebParams::validate() const {
  std::set<std::string> seen;
  for (const std::string& entry : topics) {
    const std::size_t colon = entry.find(':');
    TopicKind kind;
    if (colon == std::string::npos || !parse_kind(entry.substr(0, colon), kind)) {
      return "topics: '" + entry +
             "' is not \"kind:topic\" with kind point_cloud, path, odometry, uav_track, log or detections";
    }
    const std::string topic = entry.substr(colon + 1);
    if (!core::is_valid_topic_name(topic)) return "topics: '" + topic + "' is not a valid topic name";
    if (!seen.insert(topic).second) return "topics: '" + topic + "' is listed twice";
  }
  // A topic has one type: a page role's topic that is also offered to
  // Foxglove, or shared by two roles, must be of the same kind.
  const std::vector<TopicSpec> specs = topic_specs();
  std::map<std::string, std::string> kind_of;  // topic -> kind or role's type
  for (const TopicSpec& spec : specs) kind_of[spec.topic] = to_string(spec.kind);
  const std::map<std::string, std::string> role_kind = {
      {"cloud", "point_cloud"}, {"ugv_pose", "odometry"}, {"uav_pose", "odometry"}, {"ugv_path", "path"},
      {"uav_path", "path"}, {"uav_track", "uav_track"}, {"planner_status", "PlannerStatus"},
      {"gimbal", "GimbalState"}, {"uav_setpoint", "VelocitySetpoint"}, {"progress", "TunnelProgress"},
      {"health", "ComponentHealth"}, {"ugv_detections", "detections"}, {"uav_detections", "detections"}};
  for (const auto& [role, topic] : page_topics()) {
    if (!core::is_valid_topic_name(topic)) return "page." + role + ": '" + topic + "' is not a valid topic name";
    const std::string& kind = role_kind.at(role);
    const auto [it, inserted] = kind_of.emplace(topic, kind);
    if (!inserted && it->second != kind) {
      return "page." + role + ": topic '" + topic + "' is " + it->second + " elsewhere in the parameters, not " + kind;
    }
  }
  if (!password_hash.empty() && !password_hash_file.empty()) {
    return "auth.password_hash and auth.password_hash_file are both set: give one";
  }
  if (!password_hash.empty()) {
    try {
      parse_password_hash(password_hash);
    } catch (const std::invalid_argument& e) {
      return "auth.password_hash: " + std::string(e.what());
    }
  }
  return "";
}

std::string MonitorWebParams::load_password_hash() const {
  if (password_hash_file.empty()) return password_hash;
  std::ifstream in(password_hash_file);
  std::string line;
  if (!in || !std::getline(in, line)) {
    throw core::ConfigError({}, "monitor/web: auth.password_hash_file: cannot read '" + password_hash_file + "'");
  }
  const std::size_t first = line.find_first_not_of(" \t\r");
  const std::size_t last = line.find_last_not_of(" \t\r");
  const std::string hash = first == std::string::npos ? "" : line.substr(first, last - first + 1);
  try {
    parse_password_hash(hash);
  } catch (const std::invalid_argument& e) {
    throw core::ConfigError({}, "monitor/web: auth.password_hash_file '" + password_hash_file + "': " + e.what());
  }
  return hash;
}

std::vector<TopicSpec> MonitorWebParams::topic_specs() const {
  std::vector<TopicSpec> specs;
  for (const std::string& entry : topics) {
    const std::size_t colon = entry.find(':');
    TopicSpec spec{TopicKind::kLog, entry.substr(colon + 1)};
    parse_kind(entry.substr(0, colon), spec.kind);
    specs.push_back(spec);
  }
  return specs;
}

}  // namespace flisp::monitor_web
