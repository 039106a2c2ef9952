# Table I scenario 5: several people on a straight, two of them walking.
name: straight_several_people
description: Scenario 5 of Table I, three people ahead of the UGV - one standing, one crossing, one walking away.
section: {shape: circular, diameter_m: 13.0}
segments:
  - {type: straight, length_m: 120}
people:
  - {name: standing, station_m: 35, lateral_m: 1.0}
  - name: crossing
    station_m: 50
    lateral_m: -2.0
    walk: {to_station_m: 50, to_lateral_m: 2.0, speed_mps: 0.5}
  - name: walking_away
    station_m: 62
    lateral_m: -0.8
    radius_m: 0.3
    height_m: 1.75
    walk: {to_station_m: 90, speed_mps: 0.8}
ugv_start: {station_m: 10}
