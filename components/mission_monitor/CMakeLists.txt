# The mission monitor (docs/components/mission_monitor.md). flisp_mission_monitor:
# the mission's statistics, end rule, progress line and summary, no DDS, no
# framework; component/: the mission/monitor component around it.
flisp_library(flisp_mission_monitor
  SOURCES sample_stats.cc planner_cycles.cc driven_track.cc planned_paths.cc
    obstacle_clearance.cc cruise_speed.cc hold_record.cc collision_log.cc cpu_shares.cc
    mission_end.cc number_text.cc pose_pairing.cc mission_record.cc progress_line.cc json_value.cc
    summary_json.cc summary_text.cc
  LIBS Eigen3::Eigen flisp_sim_world flisp_path_metrics)
add_subdirectory(component)
