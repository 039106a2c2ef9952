# The tunnel mission (config/missions/tunnel_processes.yaml) on the UGV and the
# ground station on a second host, across a wireless bridge that may carry no
# multicast: discovery is unicast to the two hosts' addresses, and every sample
# goes over UDP (no shared memory, so two hosts on one machine behave as two
# machines). Real-time pace under the simulated clock: a cut link holds up no
# one (lock-step would wait for the station). docs/deployment_two_hosts.md.
# On two machines (each runs its own part; the addresses are theirs):
#   ugv$ build/apps/flisp launch config/deployments/two_host.yaml --host ugv --ugv_ip 192.168.1.10 --gcs_ip 192.168.1.20
#   gcs$ build/apps/flisp launch config/deployments/two_host.yaml --host gcs --ugv_ip 192.168.1.10 --gcs_ip 192.168.1.20
#   gcs$ build/apps/flisp record ugv/path ugv/status uav/path uav/status --deployment config/deployments/two_host.yaml ...
# The defaults are the addresses tests/integration/two_host_test.cc gives its network namespaces.
name: two_host
domain_id: ${domain}
arguments:
  domain: {default: "133", help: "DDS domain id"}
  ugv_ip: {default: 10.233.0.1, help: "the UGV's address on the bridge"}
  gcs_ip: {default: 10.233.0.2, help: "the ground station's address on the bridge"}
  world: {default: config/worlds/straight.yaml, help: "world file (docs/worlds.md)"}
  columns: {default: "1024", help: "LiDAR columns per sweep (512 halves the simulator's CPU)"}
  speed: {default: "1.0", help: "UGV cruise speed, m/s"}
  seed: {default: "1", help: seed of every simulator noise source}
  duration: {default: "0", help: "the mission monitor ends the mission after this much simulated time, s (0 = never)"}
  summary: {default: /tmp/flisp_two_host.json, help: "JSON file the mission monitor writes its summary to"}
  port: {default: "8765", help: "TCP port of the ground station's page"}
  bind: {default: 127.0.0.1, help: "address the page listens on (0.0.0.0: every interface)"}
clock: {mode: simulated, topic: flisp/clock}
transport:
  shared_memory: false
  # Each host finds its own address in the list (an address of the other host is ignored).
  interfaces: [${ugv_ip}, ${gcs_ip}]
  peers: [${ugv_ip}, ${gcs_ip}]
  multicast_discovery: false
hosts:
  - {name: ugv, address: "${ugv_ip}"}
  - {name: gcs, address: "${gcs_ip}"}
processes:
  # ------------------------------------------------------------------ UGV
  - name: simulation
    host: ugv
    components:
      - name: clock
        type: core/sim_clock
        params: {step_s: 0.01, real_time_factor: 1}
        remap: {clock: flisp/clock, clock_ack: flisp/clock_ack}
      - name: sim_ugv
        type: sim/ugv
        params: {world: "${world}", seed: ${seed}}
        remap: {cmd_vel: ugv/cmd_vel, ground_truth: sim/ugv/ground_truth, odometry: ugv/odometry,
                imu: os/imu, progress: sim/ugv/progress, centreline: sim/centreline,
                collision: sim/ugv/collision}
      - name: lidar
        type: sim/os1_lidar
        params: {world: "${world}", columns: ${columns}, rate_hz: 10, seed: ${seed}, threads: 1}
        remap: {pose: sim/ugv/ground_truth, uav_pose: sim/uav/ground_truth, cloud: os/points}
      - name: sim_uav
        type: sim/uav
        params: {world: "${world}", seed: ${seed}}
        remap: {setpoint: uav/setpoint, ground_truth: sim/uav/ground_truth,
                collision: sim/uav/collision}
      - name: uav_tracker
        type: sim/uav_tracker
        remap: {ugv_pose: sim/ugv/ground_truth, uav_pose: sim/uav/ground_truth,
                relative_pose: uav/relative_pose}
  - name: ugv
    host: ugv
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
                trajectory: ugv/trajectory, operator_command: uav/operator}
  - name: uav
    host: ugv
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
  - name: mission
    host: ugv
    ends_launch: true
    components:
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
  # ------------------------------------------------------- ground station
  # The page without the cloud (1 MB a sweep is more than a bridge should carry
  # for a picture); "the link" is the UGV host's health stream.
  - name: station
    host: gcs
    components:
      - name: station
        type: monitor/web
        params:
          http: {port: ${port}, bind: ${bind}}
          topics: ['path:ugv/path', 'path:uav/path', 'odometry:sim/ugv/ground_truth',
                   'odometry:sim/uav/ground_truth', 'log:flisp/log']
          page: {ugv_pose: sim/ugv/ground_truth, uav_pose: sim/uav/ground_truth,
                 ugv_path: ugv/path, uav_path: uav/path, planner_status: ugv/status,
                 uav_setpoint: uav/setpoint, progress: sim/ugv/progress, link_hosts: [ugv]}
        remap: {operator_command: uav/operator}
external_topics: [flisp/log]
