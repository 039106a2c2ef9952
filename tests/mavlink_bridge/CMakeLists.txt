# Tests of components/mavlink_bridge: its parts alone, and the bridge against the
# simulated PX4 (components/sim_px4) over UDP on 127.0.0.1 (ephemeral ports).
flisp_test(mavlink_bridge_parts_test SOURCES bridge_parts_test.cc
  LIBS flisp_mavlink_bridge LABELS mavlink TIMEOUT 60)
flisp_test(mavlink_bridge_px4_loop_test SOURCES bridge_px4_loop_test.cc
  LIBS flisp_mavlink_bridge flisp_mavlink_udp px4_offboard_emulator LABELS mavlink TIMEOUT 60)

# sim/uav + sim/px4 + uav/mavlink_bridge over DDS (domains 231-232) and UDP on 127.0.0.1.
flisp_test(mavlink_bridge_component_test SOURCES bridge_component_test.cc
  LIBS flisp_runtime flisp_test_support LABELS mavlink TIMEOUT 120)
flisp_link_components(mavlink_bridge_component_test)

# The bridge's frames, captured from a socket, decoded by node-mavlink (tests/node).
flisp_test(mavlink_bridge_node_capture_test SOURCES bridge_node_capture_test.cc ../mavlink/mavlink_fields.cc
  LIBS flisp_mavlink_bridge flisp_mavlink_udp flisp_test_support LABELS mavlink TIMEOUT 60)
