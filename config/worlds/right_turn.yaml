# Table I scenario 2 (right): a straight run into a 60 m radius right-hand curve.
name: right_turn
description: Scenario 2 of Table I, turning right - 30 m straight, a 60 deg arc of 60 m radius, 30 m straight.
section: {shape: circular, diameter_m: 13.0}
segments:
  - {type: straight, length_m: 30}
  - {type: arc, radius_m: 60, angle_deg: 60, turn: right}
  - {type: straight, length_m: 30}
ugv_start: {station_m: 8}
