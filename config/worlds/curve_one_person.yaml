# Table I scenario 6: one person in a left-hand curve, hidden from the start by the bend.
name: curve_one_person
description: Scenario 6 of Table I, the left turn with a person standing on the centreline in the curve.
section: {shape: circular, diameter_m: 13.0}
segments:
  - {type: straight, length_m: 30}
  - {type: arc, radius_m: 60, angle_deg: 60, turn: left}
  - {type: straight, length_m: 30}
people:
  - {name: worker, station_m: 55, lateral_m: 0.0}
ugv_start: {station_m: 8}
