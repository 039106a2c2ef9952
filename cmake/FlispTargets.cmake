# Helpers that give every target of ours the same include root and warnings.

# flisp_library(NAME SOURCES ... [LIBS ...]): a static library of our code.
function(flisp_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${FLISP_WARNINGS})
  target_link_libraries(${name} PUBLIC ${ARG_LIBS})
endfunction()

# flisp_component(NAME SOURCES ... [LIBS ...]): a component library. Components
# register themselves by name from a static initialiser, so the library is
# linked whole into every program that loads components.
function(flisp_component name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  flisp_library(${name} SOURCES ${ARG_SOURCES} LIBS flisp_core ${ARG_LIBS})
  set_property(GLOBAL APPEND PROPERTY FLISP_COMPONENT_LIBRARIES ${name})
endfunction()

# flisp_link_components(TARGET): link every component library declared so far.
function(flisp_link_components target)
  get_property(libs GLOBAL PROPERTY FLISP_COMPONENT_LIBRARIES)
  foreach(lib ${libs})
    target_link_libraries(${target} PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,${lib}>")
  endforeach()
endfunction()

# flisp_test(NAME SOURCES ... [LIBS ...] [LABELS ...] [TIMEOUT s]): a Catch2 test
# executable registered with CTest under NAME.
function(flisp_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${FLISP_WARNINGS})
  target_link_libraries(${name} PRIVATE flisp_catch_main ${ARG_LIBS})
  add_test(NAME ${name} COMMAND ${name})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  set_tests_properties(${name} PROPERTIES TIMEOUT ${ARG_TIMEOUT}
    ENVIRONMENT "FLISP_BUILD_DIR=${PROJECT_BINARY_DIR};FLISP_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  if(ARG_LABELS)
    set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}")
  endif()
endfunction()
