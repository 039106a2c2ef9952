# Replay tests (components/recording/replay). DDS domains 215-219.
flisp_test(replay_player_test
  SOURCES player_test.cc topic_selection_test.cc replay_terminal_test.cc
  LIBS flisp_replay LABELS recording)

flisp_test(replay_cdr_deserializer_test
  SOURCES cdr_deserializer_test.cc
  LIBS flisp_replay_cdr flisp_recording flisp_point_cloud_utils LABELS recording)

# The component in one process; writes its recordings with the recorder.
flisp_test(replay_component_test
  SOURCES replay_component_test.cc
  LIBS flisp_runtime flisp_test_support flisp_point_cloud_utils flisp_recording
  LABELS recording TIMEOUT 120)
flisp_link_components(replay_component_test)

# `flisp replay`, `flisp record` and replay.yaml as processes.
flisp_test(replay_processes_test
  SOURCES replay_processes_test.cc
  LIBS flisp_replay_cdr flisp_recording flisp_test_support flisp_point_cloud_utils
  LABELS recording integration TIMEOUT 300)
add_dependencies(replay_processes_test flisp)
