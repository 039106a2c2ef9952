# Table I scenario 8: a sluice gate across a straight, approached forwards.
# The UAV flies above the gate's opening and must dive under its lintel.
# sluice_gate_reverse.yaml is the same tunnel approached from the other side.
name: sluice_gate
description: Scenario 8 of Table I, a 1 m thick gate at station 60 with a 4 m wide, 3.5 m high opening; the vehicles start 40 m before it.
section: {shape: circular, diameter_m: 13.0}
segments:
  - {type: straight, length_m: 120}
gates:
  - name: gate
    station_m: 60
    thickness_m: 1.0
    opening_width_m: 4.0
    opening_height_m: 3.5
ugv_start: {station_m: 20, heading_deg: 0}
uav_start: {station_m: 20, heading_deg: 0, height_m: 5.0}
