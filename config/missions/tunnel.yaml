# The closed loop in one process: simulator (clock, UGV, OS1-64, UAV), the
# FLISP UGV and UAV planners and both trajectory followers. The gimbal rig
# (sim/gimbal_rig) joins when its tracker exists; nothing here reads it yet,
# and its camera and Livox would cost a quarter of the simulation's time.
# Run from the repository root (world paths are relative to it):
#   build/apps/flisp run config/missions/tunnel.yaml --world config/worlds/left_turn.yaml
#   build/apps/flisp run config/missions/tunnel.yaml --realtime --speed 0.8 --seed 3
#   build/apps/flisp topic echo sim/ugv/progress --deployment config/missions/tunnel.yaml
# Both vehicles start at station ${start} (the world's own start poses are
# overridden), so that the UAV follower's odom_from_pose (sim/uav gives the
# world frame, the UGV's odom is the world shifted to the UGV's start) is
# known here: odom = world - (start, 0, 0) on a first segment along x.
name: tunnel
domain_id: ${domain}
arguments:
  domain: {default: "71", help: "DDS domain id (give each mission on one network its own)"}
  world: {default: config/worlds/field_site.yaml, help: "world file (docs/worlds.md)"}
  pace: {default: fast, choices: {fast: 0, realtime: 1}, help: "clock pace (sim_clock real_time_factor)"}
  speed: {default: "1.0", help: "UGV cruise speed, m/s (ugv follower cruise.speed_mps and limits.max_speed_mps)"}
  ack_timeout: {default: "5", help: "sim_clock ack_timeout_s; 0.01 while watching with flisp topic echo/hz (their readers stall the lock-step barrier for good)"}
  seed: {default: "1", help: seed of every simulator noise source}
  duration: {default: "0", help: "stop the clock after this much simulated time, s (0 = never)"}
  start: {default: "10", help: "start station of both vehicles, m; on the first straight segment"}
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
        params: {step_s: 0.01, real_time_factor: ${pace}, duration_s: ${duration}, ack_timeout_s: ${ack_timeout}, lockstep_processes: [mission]}
        remap: {clock: flisp/clock, clock_ack: flisp/clock_ack}
      - name: sim_ugv
        type: sim/ugv
        params:
          world: "${world}"
          seed: ${seed}
          start: {override: true, station_m: ${start}, lateral_m: 0, heading_rad: 0}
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
          start: {override: true, station_m: ${start}, lateral_m: 0, heading_rad: 0, height_m: 3.0}
        remap: {setpoint: uav/setpoint, ground_truth: sim/uav/ground_truth,
                collision: sim/uav/collision}
      # ----------------------------------------------------------- planners
      - name: ugv_planner
        type: ugv/flisp_planner
        params: {attitude: {tunnel_diameter_m: 13}}
        remap: {cloud: os/points, imu: os/imu, path: ugv/path, status: ugv/status}
      - name: uav_planner
        type: uav/flisp_planner
        remap: {ugv_path: ugv/path, cloud: os/points, path: uav/path, status: uav/status}
      # -------------------------------------------------------- controllers
      - name: ugv_follower
        type: ugv/trajectory_follower
        params:
          limits: {max_speed_mps: ${speed}}
          cruise: {enabled: true, speed_mps: ${speed}}
        remap: {path: ugv/path, odometry: ugv/odometry, cmd_vel: ugv/cmd_vel,
                trajectory: ugv/trajectory}
      - name: uav_follower
        type: uav/trajectory_follower
        params:
          odom_from_pose: {x_m: -${start}}
        remap: {path: uav/path, ugv_odometry: ugv/odometry, uav_pose: sim/uav/ground_truth,
                setpoint: uav/setpoint, trajectory: uav/trajectory}
