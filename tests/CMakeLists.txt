add_library(flisp_catch_main STATIC catch_main.cc)
target_link_libraries(flisp_catch_main PUBLIC Catch2::Catch2)

# Every tests/core/*_test.cc is one test executable against the framework.
file(GLOB core_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*_test.cc)
foreach(test_source ${core_tests})
  get_filename_component(test_name ${test_source} NAME_WE)
  flisp_test(core_${test_name} SOURCES ${test_source}
    LIBS flisp_runtime flisp_introspection flisp_test_support LABELS core)
  flisp_link_components(core_${test_name})
endforeach()

add_subdirectory(support)
add_subdirectory(integration)
add_subdirectory(interop)
add_subdirectory(bench)
add_subdirectory(ugv_planner)
add_subdirectory(ugv_planner_component)
add_subdirectory(trajectory)
add_subdirectory(controllers)
add_subdirectory(uav_planner)
add_subdirectory(pcd_io)
add_subdirectory(path_metrics)
add_subdirectory(mission_monitor)
add_subdirectory(apps)
add_subdirectory(fuzz)

# The simulator's tests, one folder per simulator library (tests/sim_*).
file(GLOB sim_test_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sim_*)
foreach(dir ${sim_test_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
