# Table I scenario 3: curves one after the other, left, right, left.
name: consecutive_curves
description: Scenario 3 of Table I, an S and a further bend - arcs of 50, 50 and 60 m radius with no straight between them.
section: {shape: circular, diameter_m: 13.0}
segments:
  - {type: straight, length_m: 15}
  - {type: arc, radius_m: 50, angle_deg: 40, turn: left}
  - {type: arc, radius_m: 50, angle_deg: 40, turn: right}
  - {type: arc, radius_m: 60, angle_deg: 30, turn: left}
  - {type: straight, length_m: 15}
ugv_start: {station_m: 5}
