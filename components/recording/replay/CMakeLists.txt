# Replay of recordings (docs/components/replay.md):
#   flisp_replay      the player (timing, topic selection, types; no DDS) and
#                     open_recording(), used by `flisp replay` and the component
#   flisp_replay_cdr  recorded CDR into generated messages (Fast DDS type supports)
#   flisp_replay_component  the component recording/replay
flisp_library(flisp_replay
  SOURCES player.cc topic_selection.cc recorded_type.cc typed_topics.cc open_recording.cc
          status_line.cc keyboard.cc
  LIBS flisp_core flisp_recording flisp_rosbag_import)

flisp_library(flisp_replay_cdr SOURCES cdr_deserializer.cc LIBS flisp_core flisp_msgs)

flisp_component(flisp_replay_component
  SOURCES component/replay_params.cc component/replay_component.cc
  LIBS flisp_replay flisp_replay_cdr)
