// Parameters of monitor/web (docs/components/monitor_web.md).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/parameters.h"

namespace flisp::monitor_web {

/// What a listed topic carries, and so its input type and Foxglove schema.
enum class TopicKind { kPointCloud, kPath, kOdometry, kUavTrack, kLog, kDetections };

struct TopicSpec {
  TopicKind kind;
  std::string topic;
};

struct MonitorWebParams {
  uint32_t port = 8765;  ///< foxglove_bridge's default; 0: any free port
  std::string bind = "127.0.0.1";
  std::string port_file;  ///< when set, the bound port is written there (for scripts and tests)
  std::vector<std::string> topics;  ///< "kind:topic", kind one of point_cloud, path, odometry, uav_track, log, detections
  uint32_t max_clients = 8;
  uint32_t point_budget = 20000;
  uint32_t client_queue_mib = 16;
  double stall_timeout_s = 10.0;

  /// The page's inputs (each "" = not shown): topics, as roles.
  struct Page {
    std::string cloud, ugv_pose, uav_pose, ugv_path, uav_path, planner_status, gimbal, uav_track, uav_setpoint,
        progress, ugv_detections, uav_detections;
    std::string health = "flisp/health";
    uint32_t cloud_points = 3000;
    std::vector<std::string> link_hosts;  ///< hosts whose health stream is the link state
  } page;
  double link_timeout_s = 3.0;
  double clock_skew_s = 0.5;

  /// The login: "" = no login possible, so no commands.
  std::string password_hash;
  /// Or the file holding it (one line; for deployments that keep it out of the
  /// configuration, and arguments, whose values cannot hold a hash's '$').
  std::string password_hash_file;
  double session_s = 1800;
  uint32_t max_failed_logins = 5;
  double failed_login_window_s = 60;
  /// Accepted commands wait at most this long for the component's timer,
  /// which publishes them (outputs are written from the component's executor).
  double command_period_s = 0.05;

  void declare(core::ParameterDeclaration& d);
  std::string validate() const;
  /// `topics` parsed (validate() has checked them).
  std::vector<TopicSpec> topic_specs() const;
  /// The page's inputs that are set: (role, topic), role as in the parameter name.
  std::vector<std::pair<std::string, std::string>> page_topics() const;
  /// password_hash, or the first line of password_hash_file (surrounding
  /// whitespace removed); "" when neither is set. Throws core::ConfigError
  /// naming the file when it cannot be read or holds no valid hash.
  std::string load_password_hash() const;
};

/// "point_cloud", "path", "odometry", "uav_track", "log", "detections".
const char* to_string(TopicKind kind);

}  // namespace flisp::monitor_web
