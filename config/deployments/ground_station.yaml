# The ground station: the browser monitor (monitor/web, docs/components/monitor_web.md)
# in its own process, subscribed over DDS to a running mission (best effort,
# keep latest: it never slows the vehicles). Open http://127.0.0.1:8765/ for
# the page; Foxglove Studio or Lichtblick connect to ws://127.0.0.1:8765 with
# the Foxglove WebSocket protocol. Run beside a mission on the same domain:
#   build/apps/flisp run config/missions/tunnel_tracked.yaml --realtime &
#   build/apps/flisp run config/deployments/ground_station.yaml --domain 73
# Operator commands (hold, pause, arm) need a login: in a copy of this file set
# params.auth.password_hash to the password's hash (docs/components/monitor_web.md,
# "Login"); without one the page shows everything and sends no command. Commands go out on uav/operator,
# which the UAV's MAVLink bridge reads (tunnel_tracked.yaml). On a real ground
# station set --bind to its interface (0.0.0.0: every one) so other screens reach it.
name: ground_station
domain_id: ${domain}
arguments:
  domain: {default: "71", help: "DDS domain of the mission to watch (tunnel.yaml: 71, tunnel_tracked.yaml: 73)"}
  port: {default: "8765", help: "TCP port of the page and the Foxglove WebSocket"}
  bind: {default: 127.0.0.1, help: "address to listen on (0.0.0.0: every interface)"}
transport:
  interfaces: [127.0.0.1]
processes:
  - name: gcs
    components:
      - name: monitor
        type: monitor/web
        params:
          http: {port: ${port}, bind: ${bind}}
          topics: ['point_cloud:os/points', 'path:ugv/path', 'path:uav/path', 'path:ugv/trajectory',
                   'path:uav/trajectory', 'odometry:sim/ugv/ground_truth',
                   'odometry:sim/uav/ground_truth', 'uav_track:uav/track', 'log:flisp/log']
          page: {cloud: os/points, ugv_pose: sim/ugv/ground_truth, uav_pose: sim/uav/ground_truth,
                 ugv_path: ugv/path, uav_path: uav/path, planner_status: ugv/status,
                 gimbal: gimbal/state, uav_track: uav/track, uav_setpoint: uav/setpoint,
                 progress: sim/ugv/progress}
        remap: {operator_command: uav/operator}
# Published by the mission this station watches.
external_topics: [os/points, ugv/path, uav/path, ugv/trajectory, uav/trajectory,
                  sim/ugv/ground_truth, sim/uav/ground_truth, uav/track, flisp/log, ugv/status,
                  gimbal/state, uav/setpoint, sim/ugv/progress]
