# A 1.2 km flood discharge tunnel like the paper's field site (Fig. 17): an
# entrance gate, a curve near the entrance, a long straight corridor with
# maintenance staff and wet patches, and a terminal gate. The entrance gate is
# 28 m in, 18 m ahead of the missions' start (station 10): the UGV's OS1-64
# (1.1 m up, +16.6 deg) loses a 4.5 m lintel from view within 11 m of it, and
# a UAV launched closer than that would never have seen it.
name: field_site
description: 1.2 km tunnel like the paper's field site - entrance gate, right-hand curve of 150 m radius near the entrance, 1.1 km straight, people, terminal gate.
section: {shape: circular, diameter_m: 13.0}
slope_percent: 0.3
segments:
  - {type: straight, length_m: 40}
  - {type: arc, radius_m: 150, angle_deg: 25, turn: right}
  - {type: straight, length_m: 1094.55}
gates:
  - {name: entrance, station_m: 28, thickness_m: 1.5, opening_width_m: 5.0, opening_height_m: 4.5}
  - {name: terminal, station_m: 1190, thickness_m: 1.5, opening_width_m: 3.0, opening_height_m: 2.5}
people:
  - {name: curve_worker, station_m: 80, lateral_m: -1.0}
  - {name: inspector_a, station_m: 420, lateral_m: 1.2}
  - {name: inspector_b, station_m: 426, lateral_m: -1.5}
  - name: walker
    station_m: 700
    lateral_m: 0.5
    walk: {to_station_m: 760, to_lateral_m: -0.5, speed_mps: 1.0}
water:
  - {station_start_m: 300, station_end_m: 312, lateral_min_m: -2.5, lateral_max_m: 1.5, wheel_slip: 0.3}
  - {station_start_m: 1080, station_end_m: 1150, lateral_min_m: -3.0, lateral_max_m: 3.0, wheel_slip: 0.6}
ugv_start: {station_m: 3}
uav_start: {station_m: 3, height_m: 3.0}
