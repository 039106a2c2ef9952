# mission/monitor: the adapter between the mission's topics and
# flisp_mission_monitor (docs/components/mission_monitor.md).
flisp_component(flisp_mission_monitor_component
  SOURCES mission_monitor_component.cc monitor_params.cc monitor_messages.cc summary_file.cc
    terminal.cc
  LIBS flisp_mission_monitor flisp_sim_world_config flisp_msgs)
