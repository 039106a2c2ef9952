# The simulator with the gimbal tracker closing the gimbal's loop: as
# sim.yaml, plus tracker/gimbal reading the rig's images, clouds and head
# state and commanding the head; it publishes uav/relative_pose (what
# sim/uav_tracker stands in for, docs/components/gimbal_tracker.md) and
# tracker/track. The vehicles wait at their start poses (nothing commands
# them), the UAV 10 m ahead of the UGV, so the tracker acquires the UAV and
# holds it. Run from the
# repository root:
#   build/apps/flisp launch config/deployments/sim_tracker.yaml
#   build/apps/flisp topic echo tracker/track --deployment config/deployments/sim_tracker.yaml
name: sim_tracker
domain_id: 230
arguments:
  world: {default: config/worlds/field_site.yaml, help: "world file (docs/worlds.md)"}
clock: {mode: simulated, topic: flisp/clock}
transport:
  interfaces: [127.0.0.1]
  shm_segment_mib: 32
processes:
  - name: vehicles
    components:
      - name: clock
        type: core/sim_clock
        params: {step_s: 0.01, real_time_factor: 1.0}
        remap: {clock: flisp/clock, clock_ack: flisp/clock_ack}
      - name: ugv
        type: sim/ugv
        params: {world: "${world}", seed: 1}
        remap: {cmd_vel: ugv/cmd_vel, ground_truth: sim/ugv/ground_truth, odometry: ugv/odometry,
                imu: os/imu, progress: sim/ugv/progress, centreline: sim/centreline,
                collision: sim/ugv/collision}
      - name: uav
        type: sim/uav
        # 10 m ahead of the UGV (the world's start is right above it, out of
        # the head's tilt range), where it leads in a mission.
        params: {world: "${world}", seed: 2,
                 start: {override: true, station_m: 13, height_m: 2.6}}
        remap: {setpoint: uav/setpoint, ground_truth: sim/uav/ground_truth,
                collision: sim/uav/collision}
  - name: sensors
    components:
      - name: lidar
        type: sim/os1_lidar
        params: {world: "${world}", columns: 1024, rate_hz: 10, seed: 3}
        remap: {pose: sim/ugv/ground_truth, uav_pose: sim/uav/ground_truth, cloud: os/points}
      - name: gimbal
        type: sim/gimbal_rig
        params: {world: "${world}", seed: 4}
        remap: {ugv_pose: sim/ugv/ground_truth, uav_pose: sim/uav/ground_truth,
                command: gimbal/command, state: gimbal/state, image: gimbal/image,
                cloud: gimbal/points}
  - name: tracker
    components:
      - name: gimbal_tracker
        type: tracker/gimbal
        remap: {image: gimbal/image, cloud: gimbal/points, gimbal_state: gimbal/state,
                ugv_odometry: ugv/odometry, gimbal_command: gimbal/command,
                relative_pose: uav/relative_pose, track: tracker/track}
# Vehicle commands come from the mission's controllers, a teleoperation tool or a test.
external_topics: [ugv/cmd_vel, uav/setpoint]
