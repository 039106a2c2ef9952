# The framework's demo: two processes exchanging 1 MiB point clouds at 10 Hz
# through Fast DDS shared memory. The consumer prints what it sees once a
# second. Run: flisp launch config/deployments/demo.yaml (Ctrl-C stops it).
name: demo
domain_id: 42
transport:
  shm_segment_mib: 16
  interfaces: [127.0.0.1]
processes:
  - name: producer
    components:
      - name: lidar
        type: demo/synthetic_cloud_source
        params: {rate_hz: 10, rows: 64, columns: 1024, radius_m: 6.5, frame_id: lidar}
        remap: {cloud: lidar/points}
  - name: consumer
    components:
      - name: monitor
        type: demo/cloud_monitor
        params: {report_period_s: 1.0}
        remap: {cloud: lidar/points}
