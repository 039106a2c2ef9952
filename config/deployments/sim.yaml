# The simulator alone: the 1.2 km field-site tunnel with the UGV, its OS1-64
# LiDAR and IMU, the UAV and the gimbal rig, in simulated time at real-time
# pace. Nothing commands the vehicles here (they wait at their start poses);
# the mission deployment adds the planners and controllers. Run from the
# repository root (world paths are relative to the working directory):
#   build/apps/flisp launch config/deployments/sim.yaml
#   build/apps/flisp topic hz os/points --deployment config/deployments/sim.yaml
#   build/apps/flisp launch config/deployments/sim.yaml --world config/worlds/left_turn.yaml
# Faster than real time: raise clock.params.real_time_factor. Lock-step
# (repeatable runs, or as fast as the machine goes with factor 0): clock mode
# lockstep and list the processes in lockstep_processes (docs/simulator.md).
name: sim
domain_id: 44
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
        params: {world: "${world}", seed: 2}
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
# Commands come from the mission's controllers, a teleoperation tool or a test.
external_topics: [ugv/cmd_vel, uav/setpoint, gimbal/command]
