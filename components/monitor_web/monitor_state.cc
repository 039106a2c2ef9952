#include "components/monitor_web/monitor_state.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "components/monitor_web/json_text.h"
#include "components/monitor_web/point_cloud_downsample.h"
#include "components/point_cloud_utils/point_cloud_fields.h"

namespace flisp::monitor_web {
namespace {

constexpr std::size_t kLatencyWindow = 200;
constexpr std::size_t kTrajectoryPoints = 4000;
constexpr std::size_t kPathPoints = 500;

double yaw_of(const msg::Quaternion& q) {
  return std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()), 1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
}

double stamp_s(const msg::Header& h) { return h.stamp().sec() + h.stamp().nanosec() * 1e-9; }

// Coordinates with millimetre precision: the page needs no more, and the JSON stays small.
std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f", v);
  return buffer;
}

const char* planner_state_name(msg::PlannerState s) {
  switch (s) {
    case msg::PLANNER_OK: return "OK";
    case msg::PLANNER_DEGRADED: return "DEGRADED";
    case msg::PLANNER_STALE_INPUT: return "STALE_INPUT";
    case msg::PLANNER_FAILED: return "FAILED";
    case msg::PLANNER_STOPPED: return "STOPPED";
    case msg::PLANNER_INVALID_INPUT: return "INVALID_INPUT";
  }
  return "?";
}

const char* track_state_name(msg::TrackState s) {
  switch (s) {
    case msg::TRACK_SEARCHING: return "SEARCHING";
    case msg::TRACK_TRACKING: return "TRACKING";
    case msg::TRACK_COASTING: return "COASTING";
    case msg::TRACK_LOST: return "LOST";
  }
  return "?";
}

const char* component_state_name(msg::ComponentState s) {
  switch (s) {
    case msg::COMPONENT_CREATED: return "CREATED";
    case msg::COMPONENT_CONFIGURED: return "CONFIGURED";
    case msg::COMPONENT_RUNNING: return "RUNNING";
    case msg::COMPONENT_STOPPED: return "STOPPED";
    case msg::COMPONENT_FAILED: return "FAILED";
  }
  return "?";
}

// The q-quantile (0..1) of the values, nearest rank.
double quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const std::size_t rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size())));
  return values[std::min(values.size() - 1, rank == 0 ? 0 : rank - 1)];
}

}  // namespace

void MonitorState::place_locked(const std::string& frame, double& x, double& y, double& z, double& yaw) const {
  if (!ugv_.has_pose || frame.empty() || frame == ugv_.frame) return;
  const double c = std::cos(ugv_.pose.yaw), s = std::sin(ugv_.pose.yaw);
  const double wx = ugv_.pose.x + c * x - s * y, wy = ugv_.pose.y + s * x + c * y;
  x = wx;
  y = wy;
  z += ugv_.pose.z;
  yaw += ugv_.pose.yaw;
}

void MonitorState::set_path(Vehicle v, const msg::Path& path) {
  std::vector<std::array<double, 3>> points;
  const auto& poses = path.poses();
  const std::size_t stride = (poses.size() + kPathPoints - 1) / kPathPoints;
  const std::string frame = path.header().frame_id().to_string();
  std::lock_guard<std::mutex> lock(mutex_);
  for (std::size_t i = 0; i < poses.size(); i += std::max<std::size_t>(stride, 1)) {
    const auto& p = poses[i].pose().position();
    double x = p.x(), y = p.y(), z = p.z(), yaw = 0;
    place_locked(frame, x, y, z, yaw);
    points.push_back({x, y, z});
  }
  vehicle(v).path = std::move(points);
}

void MonitorState::set_detections(Vehicle v, const msg::Detections& detections) {
  static const char* const kKinds[] = {"obstacle", "person", "gate"};
  const std::string frame = detections.header().frame_id().to_string();
  std::vector<Shown> shown;
  std::lock_guard<std::mutex> lock(mutex_);
  for (const msg::Detection& d : detections.detections()) {
    Shown s;
    const auto kind = static_cast<std::size_t>(d.kind());
    s.kind = kind < 3 ? kKinds[kind] : "obstacle";
    s.label = d.label();
    s.x = d.pose().position().x();
    s.y = d.pose().position().y();
    s.z = d.pose().position().z();
    s.yaw = yaw_of(d.pose().orientation());
    place_locked(frame, s.x, s.y, s.z, s.yaw);
    s.length = d.size().x();
    s.width = d.size().y();
    s.height = d.size().z();
    s.confidence = d.confidence();
    shown.push_back(std::move(s));
  }
  (v == Vehicle::kUgv ? ugv_detections_ : uav_detections_) = std::move(shown);
}

void MonitorState::set_pose(Vehicle v, const msg::Odometry& odometry) {
  const auto& p = odometry.pose().position();
  std::lock_guard<std::mutex> lock(mutex_);
  VehicleState& s = vehicle(v);
  s.has_pose = true;
  s.pose = {p.x(), p.y(), p.z(), yaw_of(odometry.pose().orientation())};
  s.frame = odometry.header().frame_id();
  if (s.trajectory.empty() || std::hypot(p.x() - s.trajectory.back()[0], p.y() - s.trajectory.back()[1]) >= 0.1) {
    s.trajectory.push_back({p.x(), p.y()});
    if (s.trajectory.size() > kTrajectoryPoints) s.trajectory.pop_front();
  }
}

void MonitorState::set_planner_status(const msg::PlannerStatus& status) {
  std::lock_guard<std::mutex> lock(mutex_);
  has_planner_ = true;
  planner_ = status;
  planner_latency_s_.push_back(status.total_duration());
  if (planner_latency_s_.size() > kLatencyWindow) planner_latency_s_.pop_front();
}

void MonitorState::set_gimbal(const msg::GimbalState& gimbal) {
  std::lock_guard<std::mutex> lock(mutex_);
  has_gimbal_ = true;
  gimbal_ = gimbal;
}

void MonitorState::set_track(const msg::UavTrack& track) {
  std::lock_guard<std::mutex> lock(mutex_);
  has_track_ = true;
  track_ = track;
}

void MonitorState::set_uav_setpoint(const msg::VelocitySetpoint& setpoint) {
  std::lock_guard<std::mutex> lock(mutex_);
  has_setpoint_ = true;
  uav_hold_ = setpoint.hold();
  uav_hold_reason_ = setpoint.reason();
}

void MonitorState::set_progress(const msg::TunnelProgress& progress) {
  std::lock_guard<std::mutex> lock(mutex_);
  has_progress_ = true;
  progress_ = progress;
}

void MonitorState::set_health(const msg::ComponentHealth& health, double clock_s, double steady_s) {
  const std::string key = health.host() + "/" + health.process() + "/" + health.component_name();
  std::lock_guard<std::mutex> lock(mutex_);
  ComponentEntry& e = components_[key];
  // Topic rates from the message counts of two consecutive reports.
  const double dt = steady_s - e.received_steady;
  if (e.received_steady > 0 && dt > 0) {
    for (const auto& port : health.ports()) {
      const std::string name = (port.direction() == msg::PORT_INPUT ? "in:" : "out:") + port.topic();
      for (const auto& old : e.health.ports()) {
        if (old.port() == port.port() && old.direction() == port.direction() && port.messages() >= old.messages()) {
          e.rates[name] = static_cast<double>(port.messages() - old.messages()) / dt;
        }
      }
    }
  }
  e.health = health;
  e.received_steady = steady_s;
  e.skew_s = clock_s - stamp_s(health.header());
  host_seen_steady_[health.host()] = steady_s;
}

void MonitorState::set_cloud(const msg::PointCloud& cloud, std::size_t budget) {
  const std::vector<std::size_t> kept = select_points(cloud, budget);
  const cloud::XyzLayout layout = cloud::XyzLayout::of(cloud);
  std::vector<float> xyz;
  xyz.reserve(kept.size() * 3);
  std::lock_guard<std::mutex> lock(mutex_);
  const bool place = ugv_.has_pose && cloud.header().frame_id() != ugv_.frame;
  const double c = std::cos(ugv_.pose.yaw), s = std::sin(ugv_.pose.yaw);
  for (const std::size_t start : kept) {
    const uint8_t* point = cloud.data().data() + start;
    double x = cloud::read_coordinate(point, layout.offsets[0], layout.is_double);
    double y = cloud::read_coordinate(point, layout.offsets[1], layout.is_double);
    double z = cloud::read_coordinate(point, layout.offsets[2], layout.is_double);
    if (place) {
      const double wx = ugv_.pose.x + c * x - s * y, wy = ugv_.pose.y + s * x + c * y;
      x = wx;
      y = wy;
      z += ugv_.pose.z;
    }
    xyz.push_back(static_cast<float>(x));
    xyz.push_back(static_cast<float>(y));
    xyz.push_back(static_cast<float>(z));
  }
  cloud_frame_ = place ? ugv_.frame : cloud.header().frame_id();
  cloud_xyz_ = std::move(xyz);
}

std::vector<MonitorState::Alarm> MonitorState::alarms(double steady_s) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return alarms_locked(steady_s);
}

std::vector<MonitorState::Alarm> MonitorState::alarms_locked(double steady_s) const {
  std::vector<Alarm> out;
  if (has_planner_) {
    const msg::PlannerState s = planner_.state();
    if (s == msg::PLANNER_STOPPED || s == msg::PLANNER_FAILED || s == msg::PLANNER_STALE_INPUT ||
        s == msg::PLANNER_INVALID_INPUT) {
      out.push_back({"planner", "planner " + planner_.planner() + " " + planner_state_name(s) +
                                    (planner_.reason().empty() ? "" : ": " + planner_.reason())});
    }
  }
  if (has_track_ && track_.state() == msg::TRACK_LOST) {
    out.push_back({"track_lost", "UAV tracking lost (" + num(track_.time_since_measurement()) + " s without a fix)"});
  }
  if (has_setpoint_ && uav_hold_) {
    out.push_back({"uav_hold", "UAV hold" + (uav_hold_reason_.empty() ? "" : ": " + uav_hold_reason_)});
  }
  for (const std::string& host : limits_.hosts) {
    const auto seen = host_seen_steady_.find(host);
    if (seen == host_seen_steady_.end()) {
      out.push_back({"link_lost", "link to " + host + ": no health received yet"});
    } else if (steady_s - seen->second > limits_.link_timeout_s) {
      out.push_back({"link_lost", "link to " + host + " lost: health silent for " + num(steady_s - seen->second) + " s"});
    }
  }
  for (const auto& [key, e] : components_) {
    if (std::fabs(e.skew_s) > limits_.clock_skew_s) {
      out.push_back({"clock_skew", "clock skew " + num(e.skew_s) + " s at " + key});
    }
    if (e.health.state() == msg::COMPONENT_FAILED) {
      out.push_back({"component_failed", key + " FAILED: " + e.health.message()});
    }
    // A process that hangs or died says nothing: its silence is the alarm.
    if (steady_s - e.received_steady > limits_.link_timeout_s) {
      out.push_back({"component_silent", key + " silent: no health for " + num(steady_s - e.received_steady) + " s"});
    }
  }
  return out;
}

std::string MonitorState::state_json(double clock_s, double steady_s) const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::string out = "{\"time\":" + num(clock_s);
  const auto vehicle_json = [](const VehicleState& v) {
    std::string j = "{\"pose\":";
    j += v.has_pose ? "{\"x\":" + num(v.pose.x) + ",\"y\":" + num(v.pose.y) + ",\"z\":" + num(v.pose.z) +
                          ",\"yaw\":" + num(v.pose.yaw) + "}"
                    : "null";
    j += ",\"path\":[";
    for (std::size_t i = 0; i < v.path.size(); ++i) {
      j += (i ? ",[" : "[") + num(v.path[i][0]) + "," + num(v.path[i][1]) + "," + num(v.path[i][2]) + "]";
    }
    j += "],\"trajectory\":[";
    for (std::size_t i = 0; i < v.trajectory.size(); ++i) {
      j += (i ? ",[" : "[") + num(v.trajectory[i][0]) + "," + num(v.trajectory[i][1]) + "]";
    }
    return j + "]}";
  };
  out += ",\"ugv\":" + vehicle_json(ugv_) + ",\"uav\":" + vehicle_json(uav_);
  out += ",\"planner\":";
  if (has_planner_) {
    const std::vector<double> window(planner_latency_s_.begin(), planner_latency_s_.end());
    out += "{\"planner\":" + json_quote(planner_.planner()) + ",\"state\":\"" + planner_state_name(planner_.state()) +
           "\",\"reason\":" + json_quote(planner_.reason()) + ",\"latency_ms\":{\"median\":" +
           num(quantile(window, 0.5) * 1e3) + ",\"p99\":" + num(quantile(window, 0.99) * 1e3) + "},\"history_ms\":[";
    for (std::size_t i = 0; i < window.size(); ++i) out += (i ? "," : "") + num(window[i] * 1e3);
    out += "]}";
  } else {
    out += "null";
  }
  out += ",\"gimbal\":" + (has_gimbal_ ? "{\"pan\":" + num(gimbal_.pan()) + ",\"tilt\":" + num(gimbal_.tilt()) + "}"
                                       : std::string("null"));
  out += ",\"track\":" + (has_track_ ? "{\"state\":\"" + std::string(track_state_name(track_.state())) +
                                           "\",\"x\":" + num(track_.position().x()) + ",\"y\":" +
                                           num(track_.position().y()) + ",\"z\":" + num(track_.position().z()) +
                                           ",\"time_since_measurement_s\":" + num(track_.time_since_measurement()) + "}"
                                     : std::string("null"));
  out += ",\"uav_hold\":" + (has_setpoint_ ? "{\"hold\":" + std::string(uav_hold_ ? "true" : "false") +
                                                 ",\"reason\":" + json_quote(uav_hold_reason_) + "}"
                                           : std::string("null"));
  out += ",\"progress\":" + (has_progress_ ? "{\"station\":" + num(progress_.station()) + ",\"length\":" +
                                                 num(progress_.length()) + ",\"fraction\":" +
                                                 num(progress_.length() > 0 ? progress_.station() / progress_.length() : 0) + "}"
                                           : std::string("null"));
  out += ",\"detections\":[";
  bool first_detection = true;
  for (const auto& [source, list] : {std::pair{"ugv", &ugv_detections_}, std::pair{"uav", &uav_detections_}}) {
    for (const Shown& d : *list) {
      out += std::string(first_detection ? "" : ",") + "{\"source\":\"" + source + "\",\"kind\":\"" + d.kind +
             "\",\"label\":" + json_quote(d.label) + ",\"x\":" + num(d.x) + ",\"y\":" + num(d.y) +
             ",\"z\":" + num(d.z) + ",\"yaw\":" + num(d.yaw) + ",\"length\":" + num(d.length) +
             ",\"width\":" + num(d.width) + ",\"height\":" + num(d.height) +
             ",\"confidence\":" + num(d.confidence) + "}";
      first_detection = false;
    }
  }
  out += "]";
  out += ",\"components\":[";
  bool first = true;
  for (const auto& [key, e] : components_) {
    const double age = steady_s - e.received_steady;
    out += std::string(first ? "" : ",") + "{\"name\":" + json_quote(key) + ",\"type\":" +
           json_quote(e.health.component_type()) + ",\"state\":\"" + component_state_name(e.health.state()) +
           "\",\"alive\":" + (age <= limits_.link_timeout_s ? "true" : "false") + ",\"age_s\":" + num(age) +
           ",\"cpu\":" + num(e.health.cpu_fraction()) + ",\"handler_p99_ms\":" + num(e.health.handler_time_p99() * 1e3) +
           ",\"rates\":{";
    bool first_rate = true;
    for (const auto& [port, rate] : e.rates) {
      out += std::string(first_rate ? "" : ",") + json_quote(port) + ":" + num(rate);
      first_rate = false;
    }
    out += "}}";
    first = false;
  }
  out += "],\"links\":[";
  for (std::size_t i = 0; i < limits_.hosts.size(); ++i) {
    const auto seen = host_seen_steady_.find(limits_.hosts[i]);
    const double age = seen == host_seen_steady_.end() ? -1 : steady_s - seen->second;
    out += std::string(i ? "," : "") + "{\"host\":" + json_quote(limits_.hosts[i]) + ",\"up\":" +
           (age >= 0 && age <= limits_.link_timeout_s ? "true" : "false") + ",\"age_s\":" + (age < 0 ? "null" : num(age)) + "}";
  }
  out += "],\"alarms\":[";
  const std::vector<Alarm> alarms = alarms_locked(steady_s);
  for (std::size_t i = 0; i < alarms.size(); ++i) {
    out += std::string(i ? "," : "") + "{\"kind\":\"" + alarms[i].kind + "\",\"text\":" + json_quote(alarms[i].text) + "}";
  }
  return out + "]}";
}

std::string MonitorState::cloud_json() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::string out = "{\"frame\":" + json_quote(cloud_frame_) + ",\"points\":[";
  char buffer[24];
  for (std::size_t i = 0; i < cloud_xyz_.size(); ++i) {
    std::snprintf(buffer, sizeof buffer, i ? ",%.2f" : "%.2f", static_cast<double>(cloud_xyz_[i]));
    out += buffer;
  }
  return out + "]}";
}

}  // namespace flisp::monitor_web
