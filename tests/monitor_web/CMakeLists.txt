# Tests of components/monitor_web: HTTP and WebSocket parsing, the send
# queue, the Foxglove conversions, the server over loopback (slow clients
# included), the Foxglove endpoint against @foxglove/ws-protocol and
# protobufjs (tests/monitor_web/check_foxglove.mjs, packages in tests/node),
# and monitor/web over DDS (domains 204 and 205).
flisp_test(monitor_web_unit_test
  SOURCES http_request_test.cc websocket_test.cc send_queue_test.cc topic_rates_test.cc
  LIBS flisp_monitor_web LABELS monitor_web TIMEOUT 60)
flisp_test(monitor_web_convert_test SOURCES foxglove_convert_test.cc
  LIBS flisp_monitor_web_convert LABELS monitor_web TIMEOUT 60)
flisp_test(monitor_web_server_test SOURCES server_test.cc test_client.cc
  LIBS flisp_monitor_web LABELS monitor_web TIMEOUT 120)
flisp_test(monitor_web_foxglove_client_test SOURCES foxglove_client_test.cc
  LIBS flisp_monitor_web flisp_monitor_web_convert flisp_test_support LABELS monitor_web TIMEOUT 120)

# monitor/web in its own process (monitor_web_gcs_process: one deployment
# process with only this component linked, as `flisp run --process`) against a
# vehicle process in the test; DDS domains 204, 205.
add_executable(monitor_web_gcs_process gcs_process.cc)
target_include_directories(monitor_web_gcs_process PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(monitor_web_gcs_process PRIVATE ${FLISP_WARNINGS})
target_link_libraries(monitor_web_gcs_process PRIVATE flisp_runtime
  "$<LINK_LIBRARY:WHOLE_ARCHIVE,flisp_monitor_web_component>")
flisp_test(monitor_web_component_test SOURCES monitor_component_test.cc test_client.cc
  LIBS flisp_runtime flisp_test_support flisp_monitor_web_component LABELS monitor_web TIMEOUT 180)
target_compile_definitions(monitor_web_component_test PRIVATE
  MONITOR_WEB_GCS_PROCESS="$<TARGET_FILE:monitor_web_gcs_process>")
add_dependencies(monitor_web_component_test monitor_web_gcs_process)

# The page's state and alarms, and the login and commands over HTTP.
flisp_test(monitor_web_state_test SOURCES monitor_state_test.cc
  LIBS flisp_monitor_web_convert flisp_core LABELS monitor_web TIMEOUT 60)
flisp_test(monitor_web_auth_test SOURCES auth_test.cc test_client.cc
  LIBS flisp_monitor_web LABELS monitor_web TIMEOUT 60)

# The page in headless Chromium (check_page.mjs: Debian chromium, npm
# playwright-core and pngjs in tests/node) against monitor_web_gcs_process
# fed over DDS; domain 208.
flisp_test(monitor_web_page_test SOURCES page_test.cc
  LIBS flisp_runtime flisp_test_support flisp_monitor_web flisp_point_cloud_utils LABELS monitor_web TIMEOUT 120)
target_compile_definitions(monitor_web_page_test PRIVATE
  MONITOR_WEB_GCS_PROCESS="$<TARGET_FILE:monitor_web_gcs_process>")
add_dependencies(monitor_web_page_test monitor_web_gcs_process)

# The page against the simulated mission (check_mission_page.mjs): `flisp run
# config/missions/tunnel.yaml` with its monitor, and monitor_web_gcs_process as
# a ground station; domain 134.
flisp_test(monitor_web_mission_page_test SOURCES mission_page_test.cc
  LIBS flisp_test_support flisp_monitor_web LABELS monitor_web sim integration TIMEOUT 900)
target_compile_definitions(monitor_web_mission_page_test PRIVATE
  MONITOR_WEB_GCS_PROCESS="$<TARGET_FILE:monitor_web_gcs_process>")
add_dependencies(monitor_web_mission_page_test monitor_web_gcs_process flisp)
