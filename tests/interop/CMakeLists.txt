# Wire interoperability: a Cyclone DDS reader, built by Cyclone's idlc from the
# same idl/ files, must read what our Fast DDS writers publish, field by field.
# Test: interop_cyclone (label interop). Needs cyclonedds-dev and idlc.
option(FLISP_INTEROP_TESTS "Build the Cyclone DDS interoperability test" ON)
if(NOT FLISP_INTEROP_TESTS)
  return()
endif()

enable_language(C)
find_package(CycloneDDS REQUIRED)

# C types of the IDL files the test uses (and what they include). Types are
# final (as fastddsgen's) and carry no XTypes type information.
set(idl_dir ${PROJECT_SOURCE_DIR}/idl)
idlc_generate(TARGET flisp_cyclone_msgs
  FILES ${idl_dir}/header.idl ${idl_dir}/geometry.idl ${idl_dir}/imu.idl
        ${idl_dir}/point_cloud.idl
  INCLUDES ${idl_dir}
  FEATURES case-sensitive
  DEFAULT_EXTENSIBILITY final
  NO_TYPE_INFO)

add_executable(interop_cyclone_reader cyclone_reader.c)
set_target_properties(interop_cyclone_reader PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON)
# Warnings on our source only (idlc's generated sources are compiled here too).
set_source_files_properties(cyclone_reader.c PROPERTIES
  COMPILE_OPTIONS "-Wall;-Wextra;-Wpedantic;-Wshadow")
target_include_directories(interop_cyclone_reader PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(interop_cyclone_reader PRIVATE flisp_cyclone_msgs CycloneDDS::ddsc)

flisp_test(interop_cyclone SOURCES cyclone_interop_test.cc
  LIBS flisp_runtime flisp_test_support LABELS interop TIMEOUT 240)
target_compile_definitions(interop_cyclone PRIVATE
  FLISP_CYCLONE_READER="$<TARGET_FILE:interop_cyclone_reader>")
add_dependencies(interop_cyclone interop_cyclone_reader)
