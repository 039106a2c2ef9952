# The FLISP UGV planner on a recording instead of the live LiDAR or the
# simulator: recording/replay publishes the recorded OS1-64 cloud (os/points)
# and its IMU (os/imu) as typed messages, in the planner's process (no DDS
# between them), on the simulated clock in lock-step, so the planner finishes
# each frame before the recording moves on (none skipped, runs repeat).
# docs/components/replay.md.
#
# A recording of the simulator (sim.yaml publishes both topics):
#   build/apps/flisp launch config/deployments/sim.yaml --world config/worlds/straight.yaml &
#   build/apps/flisp record os/points os/imu --deployment config/deployments/sim.yaml \
#       --duration 30 -o /tmp/flisp_ugv_recording.mcap
# then the planner on it, at the recorded pace or as fast as it plans:
#   build/apps/flisp run config/deployments/replay.yaml
#   build/apps/flisp run config/deployments/replay.yaml --recording run.mcap --pace fast --loop true
#   build/apps/flisp topic echo ugv/status --deployment config/deployments/replay.yaml
# The paper's dataset (ROS 1 bags, docs/rosbag.md) plays directly: a bag's
# PointCloud2 and Imu topics are named as in the bag without the leading '/'
# (`flisp bag info` lists them), renamed here to the planner's inputs:
#   build/apps/flisp run config/deployments/replay.yaml --recording ugv_os1.bag \
#       --cloud_topic os1_cloud_node/points --imu_topic os1_cloud_node/imu
# outputs declares the two ports so that `flisp check` checks the wiring before
# the recording exists; once it does, the played topics must be exactly these.
name: replay
domain_id: ${domain}
arguments:
  domain: {default: "47", help: "DDS domain id (give each replay on one network its own)"}
  recording: {default: /tmp/flisp_ugv_recording.mcap, help: "the recording (MCAP or ROS 1 bag) with a point cloud and IMU topic"}
  rate: {default: "1.0", help: "replay speed factor on the (simulated) clock"}
  start: {default: "0", help: "seconds of the recording skipped"}
  duration: {default: "0", help: "seconds of the recording played (0 = to the end)"}
  loop: {default: "false", help: "true: start over at the end (the process then runs until stopped)"}
  pace: {default: realtime, choices: {fast: 0, realtime: 1}, help: "clock pace (sim_clock real_time_factor)"}
  cloud_topic: {default: os/points, help: "the recording's OS1 point cloud topic"}
  imu_topic: {default: os/imu, help: "the recording's IMU topic"}
clock: {mode: lockstep, topic: flisp/clock}
transport:
  interfaces: [127.0.0.1]
  shm_segment_mib: 32
processes:
  - name: ugv
    components:
      - name: clock
        type: core/sim_clock
        params: {step_s: 0.01, real_time_factor: ${pace}, lockstep_processes: [ugv]}
        remap: {clock: flisp/clock, clock_ack: flisp/clock_ack}
      # Ends the process (exit 0) half a second after the last message.
      - name: replay
        type: recording/replay
        params:
          file: "${recording}"
          rate: ${rate}
          start_s: ${start}
          duration_s: ${duration}
          loop: ${loop}
          period_s: 0.01
          rename: ["${cloud_topic}:=os/points", "${imu_topic}:=os/imu"]
          outputs: ["os/points=flisp::msg::PointCloud", "os/imu=flisp::msg::Imu"]
      - name: ugv_planner
        type: ugv/flisp_planner
        params: {attitude: {tunnel_diameter_m: 13}}
        remap: {cloud: os/points, imu: os/imu, path: ugv/path, centreline: ugv/centreline,
                status: ugv/status}
