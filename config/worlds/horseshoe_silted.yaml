# Not from the paper: the other section shape and the floor features together -
# a horseshoe tunnel with 0.6 m of silt, a descending slope and a water patch.
name: horseshoe_silted
description: 10 m horseshoe tunnel with 0.6 m of silt, falling 1 %, with a left-hand curve and a wet stretch.
section: {shape: horseshoe, diameter_m: 10.0, silt_depth_m: 0.6}
slope_percent: -1.0
segments:
  - {type: straight, length_m: 40}
  - {type: arc, radius_m: 45, angle_deg: 50, turn: left}
  - {type: straight, length_m: 40}
water:
  - {station_start_m: 25, station_end_m: 38, lateral_min_m: -2.0, lateral_max_m: 2.0, wheel_slip: 0.4}
ugv_start: {station_m: 5}
