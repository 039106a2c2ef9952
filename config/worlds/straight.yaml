# Table I scenario 1: a straight tunnel, nothing in it.
name: straight
description: Scenario 1 of the paper's Table I, a 120 m straight section of a 13 m circular tunnel.
section: {shape: circular, diameter_m: 13.0}
segments:
  - {type: straight, length_m: 120}
ugv_start: {station_m: 10}
uav_start: {station_m: 10, height_m: 3.0}
