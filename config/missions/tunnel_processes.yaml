# The mission of config/missions/tunnel.yaml (same components, parameters and
# arguments) spread over four processes, as on a vehicle: the simulator, the
# UGV's planner and follower, the UAV's, and the monitors (the mission's and
# the operator's page, monitor/web: --monitor_port). In lock-step every
# process acknowledges each step. The monitor's process ends the launch when the
# mission is over. A seeded run repeats the one-process result exactly
# (tests/mission/mission_processes_test.cc).
#   build/apps/flisp launch config/missions/tunnel_processes.yaml --world config/worlds/left_turn.yaml
# Keep it in step with tunnel.yaml.
name: tunnel_processes
domain_id: ${domain}
arguments:
  domain: {default: "72", help: "DDS domain id (give each mission on one network its own)"}
  world: {default: config/worlds/field_site.yaml, help: "world file (docs/worlds.md)"}
  pace: {default: fast, choices: {fast: 0, realtime: 1}, help: "clock pace (sim_clock real_time_factor)"}
  speed: {default: "1.0", help: "UGV cruise speed, m/s (ugv follower cruise.speed_mps and limits.max_speed_mps)"}
  ack_timeout: {default: "5", help: "sim_clock ack_timeout_s: wall-clock wait for a step before it is forced"}
  seed: {default: "1", help: seed of every simulator noise source}
  duration: {default: "0", help: "the monitor ends the mission after this much simulated time, s (0 = never; exit 81)"}
  summary: {default: /tmp/flisp_mission.json, help: "JSON file the mission monitor writes its summary to"}
  monitor_port: {default: "0", help: "TCP port of the operator's monitor page (0: any free port, logged)"}
  monitor_port_file: {default: "", help: "file the monitor writes its port to (empty: none)"}
  monitor_password_file: {default: "", help: "file holding the monitor login's password hash (empty: no login, no commands)"}
clock: {mode: lockstep, topic: flisp/clock}
transport:
  interfaces: [127.0.0.1]
  shm_segment_mib: 32
processes:
  - name: simulation
    components:
      - name: clock
        type: core/sim_clock
        params: {step_s: 0.01, real_time_factor: ${pace}, ack_timeout_s: ${ack_timeout}, lockstep_processes: [simulation, ugv, uav, monitor]}
        remap: {clock: flisp/clock, clock_ack: flisp/clock_ack}
      - name: sim_ugv
        type: sim/ugv
        params:
          world: "${world}"
          seed: ${seed}
        remap: {cmd_vel: ugv/cmd_vel, ground_truth: sim/ugv/ground_truth, odometry: ugv/odometry,
                imu: os/imu, progress: sim/ugv/progress, centreline: sim/centreline,
                collision: sim/ugv/collision}
      - name: lidar
        type: sim/os1_lidar
        # threads 2: in lock-step nothing else runs while a sweep is cast.
        params: {world: "${world}", columns: 1024, rate_hz: 10, seed: ${seed}, threads: 2}
        remap: {pose: sim/ugv/ground_truth, uav_pose: sim/uav/ground_truth, cloud: os/points}
      - name: sim_uav
        type: sim/uav
        params:
          world: "${world}"
          seed: ${seed}
        remap: {setpoint: uav/setpoint, ground_truth: sim/uav/ground_truth,
                collision: sim/uav/collision}
      # The gimbal tracker's stand-in: the UAV relative to the UGV's body.
      - name: uav_tracker
        type: sim/uav_tracker
        remap: {ugv_pose: sim/ugv/ground_truth, uav_pose: sim/uav/ground_truth,
                relative_pose: uav/relative_pose}
  - name: ugv
    components:
      - name: ugv_planner
        type: ugv/flisp_planner
        params: {attitude: {tunnel_diameter_m: 13}}
        remap: {cloud: os/points, imu: os/imu, path: ugv/path, centreline: ugv/centreline,
                status: ugv/status, detections: ugv/detections}
      - name: ugv_follower
        type: ugv/trajectory_follower
        params:
          limits: {max_speed_mps: ${speed}}
          cruise: {enabled: true, speed_mps: ${speed}}
        remap: {path: ugv/path, odometry: ugv/odometry, cmd_vel: ugv/cmd_vel,
                trajectory: ugv/trajectory, operator_command: flisp/operator_command}
  - name: uav
    components:
      - name: uav_planner
        type: uav/flisp_planner
        remap: {ugv_path: ugv/path, cloud: os/points, centreline: ugv/centreline,
                odometry: ugv/odometry, path: uav/path, status: uav/status, detections: uav/detections}
      - name: uav_follower
        type: uav/trajectory_follower
        params: {uav_pose_reference: ugv_base}
        remap: {path: uav/path, ugv_odometry: ugv/odometry, uav_pose: uav/relative_pose,
                setpoint: uav/setpoint, trajectory: uav/trajectory}
  - name: monitor
    ends_launch: true
    components:
      # Shows the mission's progress, ends it (exit 0 at the end of the tunnel,
      # 81 after --duration, 82 when the UGV stalls) and writes its summary.
      - name: monitor
        type: mission/monitor
        params:
          world: "${world}"
          summary: {path: "${summary}"}
          end: {max_duration_s: ${duration}}
        remap: {progress: sim/ugv/progress, ugv_truth: sim/ugv/ground_truth,
                uav_truth: sim/uav/ground_truth, ugv_status: ugv/status, uav_status: uav/status,
                ugv_path: ugv/path, uav_path: uav/path, ugv_setpoint: ugv/cmd_vel,
                uav_setpoint: uav/setpoint, ugv_collision: sim/ugv/collision,
                uav_collision: sim/uav/collision, health: flisp/health}
      # ------------------------------------------------- operator's monitor
      # The ground-station page and Foxglove endpoint (docs/components/monitor_web.md)
      # at http://127.0.0.1:<port>/ (--monitor_port; 0: a free port, logged and
      # written to --monitor_port_file). Its commands need the login
      # (--monitor_password_file: a file holding the pbkdf2-sha256 hash; none: no
      # commands); "pause mission" holds the UGV follower. Best-effort readers:
      # it never changes what the mission does (tests/monitor_web/mission_page_test.cc).
      - name: web
        type: monitor/web
        params:
          http: {port: ${monitor_port}, port_file: "${monitor_port_file}"}
          topics: ['point_cloud:os/points', 'path:ugv/path', 'path:uav/path', 'odometry:sim/ugv/ground_truth',
                   'odometry:sim/uav/ground_truth', 'detections:ugv/detections', 'detections:uav/detections',
                   'log:flisp/log']
          point_budget: 10000
          page: {cloud: os/points, ugv_pose: sim/ugv/ground_truth, uav_pose: sim/uav/ground_truth,
                 ugv_path: ugv/path, uav_path: uav/path, planner_status: ugv/status,
                 uav_setpoint: uav/setpoint, progress: sim/ugv/progress,
                 ugv_detections: ugv/detections, uav_detections: uav/detections}
          auth: {password_hash_file: "${monitor_password_file}"}
        remap: {operator_command: flisp/operator_command}
