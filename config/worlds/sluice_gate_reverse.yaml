# Table I scenario 9: the tunnel of sluice_gate.yaml, approached from the far
# side: the vehicles start beyond the gate facing back towards station 0.
name: sluice_gate_reverse
description: Scenario 9 of Table I, the sluice gate world with the vehicles 39 m past the gate, heading back through it.
section: {shape: circular, diameter_m: 13.0}
segments:
  - {type: straight, length_m: 120}
gates:
  - name: gate
    station_m: 60
    thickness_m: 1.0
    opening_width_m: 4.0
    opening_height_m: 3.5
ugv_start: {station_m: 100, heading_deg: 180}
uav_start: {station_m: 100, heading_deg: 180, height_m: 5.0}
