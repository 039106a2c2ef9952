# The closed loop as on the real team: config/missions/tunnel.yaml with the
# UAV's position from the gimbal tracker (tracker/gimbal on the simulated
# gimbal rig's camera and short-range LiDAR, docs/components/gimbal_tracker.md)
# instead of ground truth, and the UAV commanded through MAVLink 2 over UDP
# (uav/mavlink_bridge to sim/px4, the simulator's PX4 in offboard mode;
# docs/components/mavlink_bridge.md, sim_px4.md). The bridge holds the UAV when
# the track is not TRACKING (camera blinded: --blind_after S --blind_for S),
# the path goes stale, or a setpoint would leave the communication sphere or
# come near the walls. docs/mission.md, "Through the tracker and MAVLink".
# Where it differs from tunnel.yaml, and why:
#  - the UAV launches 3.5 m ahead of the UGV (straight above it the gimbal
#    cannot see it) and flies 1.8 m ahead of it (sync.target_lead_m) at 4.5 m
#    (reference.desired_height_m): the camera sees its rear marker at about 55
#    degrees of elevation, inside the 80-degree end stop, and the UAV stays
#    within 2.2 m of the sphere's centre;
#  - the UAV faces along its path (yaw_reference: path), never its direction
#    of flight: flying back to its place it would turn its marker away;
#  - the tracker predicts the UAV's yaw between marker fixes with the UAV's
#    own yaw rate from PX4 (uav_state: the bridge's vehicle_state).
# UDP is outside the lock-step barrier, so runs repeat only to within a step
# (tunnel.yaml repeats bit for bit). Give each mission on one machine its own
# --domain and --mavlink_port.
#   build/apps/flisp run config/missions/tunnel_tracked.yaml --world config/worlds/straight.yaml
#   build/apps/flisp run config/missions/tunnel_tracked.yaml --world config/worlds/straight.yaml \
#       --blind_after 40 --blind_for 3.5 --domain 73 --mavlink_port 24573
# sim/px4 starts armed, as a safety pilot would arm a real UAV before handing it
# to the companion computer; the bridge itself arms only on an operator's
# OperatorCommand on uav/operator.
name: tunnel_tracked
domain_id: ${domain}
arguments:
  domain: {default: "73", help: "DDS domain id (give each mission on one network its own)"}
  mavlink_port: {default: "24573", help: "UDP port of the simulated PX4's MAVLink socket (the bridge's is any free one)"}
  blind_after: {default: "-1", help: "fault: the gimbal camera is blinded this long after its first image, s (-1: never)"}
  blind_for: {default: "0", help: "fault: for this long, s"}
  world: {default: config/worlds/straight.yaml, help: "world file (docs/worlds.md); the tracked mission is measured on straight (docs/mission.md)"}
  pace: {default: fast, choices: {fast: 0, realtime: 1}, help: "clock pace (sim_clock real_time_factor)"}
  speed: {default: "1.0", help: "UGV cruise speed, m/s (ugv follower cruise.speed_mps and limits.max_speed_mps)"}
  ack_timeout: {default: "5", help: "sim_clock ack_timeout_s: wall-clock wait for a step before it is forced"}
  seed: {default: "1", help: seed of every simulator noise source}
  duration: {default: "0", help: "the monitor ends the mission after this much simulated time, s (0 = never; exit 81)"}
  summary: {default: /tmp/flisp_mission.json, help: "JSON file the mission monitor writes its summary to"}
clock: {mode: lockstep, topic: flisp/clock}
transport:
  interfaces: [127.0.0.1]
  shm_segment_mib: 32
processes:
  - name: mission
    components:
      # ---------------------------------------------------------- simulator
      - name: clock
        type: core/sim_clock
        params: {step_s: 0.01, real_time_factor: ${pace}, ack_timeout_s: ${ack_timeout}, lockstep_processes: [mission]}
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
        # Launched 3.5 m ahead of the UGV: straight above it the gimbal cannot see it.
        params:
          world: "${world}"
          seed: ${seed}
          start: {ahead_m: 3.5}
        remap: {setpoint: sim/uav/setpoint, ground_truth: sim/uav/ground_truth,
                collision: sim/uav/collision}
      # PX4 in offboard mode behind MAVLink: the bridge's setpoints become sim/uav's.
      - name: sim_px4
        type: sim/px4
        params: {port: ${mavlink_port}, companion_port: 0, armed_at_start: true}
        remap: {setpoint: sim/uav/setpoint, ground_truth: sim/uav/ground_truth}
      # The pan/tilt head on the UGV with its camera and short-range LiDAR.
      - name: gimbal_rig
        type: sim/gimbal_rig
        params:
          world: "${world}"
          seed: ${seed}
          faults: {camera_blind_after_s: ${blind_after}, camera_blind_duration_s: ${blind_for}}
        remap: {ugv_pose: sim/ugv/ground_truth, uav_pose: sim/uav/ground_truth,
                command: gimbal/command, state: gimbal/state, image: gimbal/image,
                cloud: gimbal/points}
      # ------------------------------------------------------------ tracker
      - name: gimbal_tracker
        type: tracker/gimbal
        params: {use_uav_state: true}
        remap: {image: gimbal/image, cloud: gimbal/points, gimbal_state: gimbal/state,
                ugv_odometry: ugv/odometry, uav_state: uav/vehicle_state,
                gimbal_command: gimbal/command, relative_pose: uav/relative_pose, track: uav/track}
      # ----------------------------------------------------------- planners
      - name: ugv_planner
        type: ugv/flisp_planner
        params: {attitude: {tunnel_diameter_m: 13}}
        remap: {cloud: os/points, imu: os/imu, path: ugv/path, centreline: ugv/centreline,
                status: ugv/status, detections: ugv/detections}
      - name: uav_planner
        type: uav/flisp_planner
        params: {reference: {desired_height_m: 4.5}}
        remap: {ugv_path: ugv/path, cloud: os/points, centreline: ugv/centreline,
                odometry: ugv/odometry, path: uav/path, status: uav/status, detections: uav/detections}
      # -------------------------------------------------------- controllers
      - name: ugv_follower
        type: ugv/trajectory_follower
        params:
          limits: {max_speed_mps: ${speed}}
          cruise: {enabled: true, speed_mps: ${speed}}
        remap: {path: ugv/path, odometry: ugv/odometry, cmd_vel: ugv/cmd_vel,
                trajectory: ugv/trajectory, operator_command: uav/operator}
      - name: uav_follower
        type: uav/trajectory_follower
        params: {uav_pose_reference: ugv_base, yaw_reference: path, sync: {target_lead_m: 1.8}}
        remap: {path: uav/path, ugv_odometry: ugv/odometry, uav_pose: uav/relative_pose,
                setpoint: uav/setpoint, trajectory: uav/trajectory}
      # The companion computer's MAVLink link to PX4, with its own safety gate.
      - name: mavlink_bridge
        type: uav/mavlink_bridge
        params:
          link: {bind_port: 0, vehicle_port: ${mavlink_port}}
        remap: {setpoint: uav/setpoint, path: uav/path, track: uav/track, uav_pose: uav/relative_pose,
                ugv_odometry: ugv/odometry, operator: uav/operator, cloud: os/points,
                vehicle_state: uav/vehicle_state, status: uav/bridge_status,
                commanded: uav/commanded}
      # ------------------------------------------------------------ monitor
      # Shows the mission's progress, ends it (exit 0 at the end of the tunnel,
      # 81 after --duration, 82 when the UGV stalls) and writes its summary.
      - name: monitor
        type: mission/monitor
        params:
          world: "${world}"
          end: {max_duration_s: ${duration}}
          summary: {path: "${summary}", listed: 50}
        remap: {progress: sim/ugv/progress, ugv_truth: sim/ugv/ground_truth,
                uav_truth: sim/uav/ground_truth, ugv_status: ugv/status, uav_status: uav/status,
                ugv_path: ugv/path, uav_path: uav/path, ugv_setpoint: ugv/cmd_vel,
                uav_setpoint: uav/commanded, ugv_collision: sim/ugv/collision,
                uav_collision: sim/uav/collision, health: flisp/health}
# Operator commands come from the ground station (the monitor) or a tool.
external_topics: [uav/operator]
