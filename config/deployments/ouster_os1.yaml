# The Ouster OS1-64 driver in the loop (docs/components/ouster_os1.md): the
# simulator's OS1-64 sends its LEGACY packets over loopback UDP, as the real
# sensor would, and the driver ouster/os1 turns them into the clouds the UGV
# planner reads; the simulator's own cloud goes to sim/os/points for
# comparison. The UGV stands at its start (nothing drives it). Run from the
# repository root:
#   build/apps/flisp launch config/deployments/ouster_os1.yaml
#   build/apps/flisp topic hz os/points --deployment config/deployments/ouster_os1.yaml
#   build/apps/flisp topic echo ugv/status --deployment config/deployments/ouster_os1.yaml
# With a real sensor, drop the simulation and planner processes and bind the
# driver to the interface facing the sensor (udp.bind_address: 0.0.0.0), with
# the unit's beam intrinsics (beams.*) and lidar_mode (columns); or replay a
# capture with pcap: {file: capture.pcap}.
name: ouster_os1
domain_id: ${domain}
arguments:
  domain: {default: "47", help: "DDS domain id"}
  world: {default: config/worlds/straight.yaml, help: "world file (docs/worlds.md)"}
  port: {default: "7502", help: "UDP port of the lidar packets on 127.0.0.1"}
clock: {mode: simulated, topic: flisp/clock}
transport:
  interfaces: [127.0.0.1]
  shm_segment_mib: 32
processes:
  - name: simulation
    components:
      - name: clock
        type: core/sim_clock
        params: {step_s: 0.01, real_time_factor: 1.0}
        remap: {clock: flisp/clock, clock_ack: flisp/clock_ack}
      - name: sim_ugv
        type: sim/ugv
        params: {world: "${world}", seed: 1}
        remap: {cmd_vel: ugv/cmd_vel, ground_truth: sim/ugv/ground_truth, odometry: ugv/odometry,
                imu: os/imu, progress: sim/ugv/progress, centreline: sim/centreline,
                collision: sim/ugv/collision}
      - name: lidar
        type: sim/os1_lidar
        params: {world: "${world}", columns: 1024, rate_hz: 10, seed: 3,
                 udp: {enabled: true, host: 127.0.0.1, lidar_port: ${port}}}
        remap: {pose: sim/ugv/ground_truth, uav_pose: sim/uav/ground_truth, cloud: sim/os/points}
  - name: driver
    components:
      - name: os1
        type: ouster/os1
        # The simulator sends no IMU packets (sim/ugv publishes os/imu itself).
        params: {columns: 1024, frame_id: os_lidar, udp: {bind_address: 127.0.0.1, lidar_port: ${port}, imu_port: 0}}
        remap: {cloud: os/points, imu: driver/os/imu}
  - name: ugv
    components:
      - name: ugv_planner
        type: ugv/flisp_planner
        params: {attitude: {tunnel_diameter_m: 13}}
        remap: {cloud: os/points, imu: os/imu, path: ugv/path, centreline: ugv/centreline,
                status: ugv/status}
external_topics: [ugv/cmd_vel, sim/uav/ground_truth]
