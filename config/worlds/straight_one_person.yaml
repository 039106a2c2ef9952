# Table I scenario 4: one person standing in the UGV's way on a straight.
name: straight_one_person
description: Scenario 4 of Table I, a person standing slightly left of the centreline 30 m ahead of the UGV.
section: {shape: circular, diameter_m: 13.0}
segments:
  - {type: straight, length_m: 120}
people:
  - {name: worker, station_m: 40, lateral_m: 0.5}
ugv_start: {station_m: 10}
