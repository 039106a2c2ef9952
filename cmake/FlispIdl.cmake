# IDL to C++ at build time with fastddsgen; the generated code is never committed.
#
# flisp_idl_library(NAME IDL_FILES ...) creates a static library NAME with the
# generated types and type supports, plus a type registry (name, hash, IDL text
# of every struct) made by cmake/GenerateTypeRegistry.cmake.
find_program(FASTDDSGEN fastddsgen REQUIRED)

function(flisp_idl_library name)
  cmake_parse_arguments(ARG "" "" "IDL_FILES" ${ARGN})
  set(out_dir ${PROJECT_BINARY_DIR}/generated/flisp/msg)
  file(MAKE_DIRECTORY ${out_dir})
  set(sources)
  set(outputs)
  set(idl_paths)
  foreach(idl ${ARG_IDL_FILES})
    get_filename_component(base ${idl} NAME_WE)
    get_filename_component(idl_path ${idl} ABSOLUTE)
    list(APPEND idl_paths ${idl_path})
    list(APPEND outputs ${out_dir}/${base}.h ${out_dir}/${base}.cxx
                        ${out_dir}/${base}PubSubTypes.h ${out_dir}/${base}PubSubTypes.cxx)
    list(APPEND sources ${out_dir}/${base}.cxx ${out_dir}/${base}PubSubTypes.cxx)
  endforeach()
  # One fastddsgen run for all files: it regenerates included files too, so
  # separate parallel runs would rewrite header.h under each other's feet.
  # -cs: case-sensitive IDL; -replace: rewrite stale files. No -typeobject:
  # its discovery data is rejected by other vendors (docs/architecture.md).
  string(JOIN " " idl_args ${idl_paths})
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND sh -c "${FASTDDSGEN} -cs -replace -d ${out_dir} ${idl_args} > ${out_dir}/fastddsgen.log 2>&1 || { cat ${out_dir}/fastddsgen.log; exit 1; }"
    DEPENDS ${idl_paths}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    COMMENT "fastddsgen ${ARG_IDL_FILES}"
    VERBATIM)

  set(registry ${PROJECT_BINARY_DIR}/generated/flisp/msg/type_registry.cc)
  add_custom_command(
    OUTPUT ${registry}
    COMMAND ${CMAKE_COMMAND} "-DIDL_FILES=${idl_paths}" -DOUTPUT=${registry}
            -P ${PROJECT_SOURCE_DIR}/cmake/GenerateTypeRegistry.cmake
    DEPENDS ${idl_paths} ${PROJECT_SOURCE_DIR}/cmake/GenerateTypeRegistry.cmake
    COMMENT "type registry for ${name}"
    VERBATIM)

  add_library(${name} STATIC ${sources} ${registry})
  target_include_directories(${name} PUBLIC ${PROJECT_BINARY_DIR}/generated ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC fastcdr fastrtps)
endfunction()
