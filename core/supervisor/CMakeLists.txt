# flisp_supervisor: starts, restarts and stops child processes for `flisp launch`
# (plain POSIX, no DDS), and removes Fast DDS shared-memory files they leave.
flisp_library(flisp_supervisor
  SOURCES process_supervisor.cc shm_leftovers.cc
  LIBS flisp_core)

# tests/CMakeLists.txt builds tests/core/supervisor_test.cc and
# tests/integration/launch_test.cc against the framework libraries only; link
# this library into them once they exist (at the end of the top directory).
function(flisp_supervisor_link_tests)
  foreach(test core_supervisor_test integration_launch_test)
    if(TARGET ${test})
      target_link_libraries(${test} PRIVATE flisp_supervisor)
    endif()
  endforeach()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL flisp_supervisor_link_tests)
