# Table I scenario 7: several people in a right-hand curve.
name: curve_several_people
description: Scenario 7 of Table I, the right turn with three people in the curve, one walking along it.
section: {shape: circular, diameter_m: 13.0}
segments:
  - {type: straight, length_m: 30}
  - {type: arc, radius_m: 60, angle_deg: 60, turn: right}
  - {type: straight, length_m: 30}
people:
  - {name: left_worker, station_m: 45, lateral_m: 1.5}
  - {name: right_worker, station_m: 58, lateral_m: -1.2}
  - name: walker
    station_m: 70
    lateral_m: 0.3
    walk: {to_station_m: 85, to_lateral_m: -0.5, speed_mps: 0.6}
ugv_start: {station_m: 8}
