# Tests of the simulated PX4 (components/sim_px4): the offboard emulator alone.
# The bridge against it over UDP is in tests/mavlink_bridge.
flisp_test(sim_px4_emulator_test SOURCES px4_emulator_test.cc
  LIBS px4_offboard_emulator LABELS sim TIMEOUT 60)
