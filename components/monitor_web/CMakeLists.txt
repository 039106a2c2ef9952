# The ground-station monitor's server side (docs/components/monitor_web.md):
# plain libraries without DDS (HTTP/1.1 and WebSocket over POSIX sockets, the
# Foxglove WebSocket protocol, Foxglove's protobuf schemas and converters from
# our IDL types), and the component monitor/web that hosts them.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)  # SHA-1 of the WebSocket handshake

# Foxglove's schemas (proto/foxglove/*.proto, written after Foxglove's published
# ones), compiled by protoc at build time; the FileDescriptorSet of all of them
# (with google/protobuf/timestamp.proto) is embedded into the library, for the
# `schema` of advertised channels.
set(foxglove_protos Vector3 Quaternion Pose PackedElementField PointCloud PosesInFrame
    FrameTransform Log Color Point3 KeyValuePair CubePrimitive LinePrimitive SceneEntity
    SceneEntityDeletion SceneUpdate TextPrimitive)
set(proto_dir ${CMAKE_CURRENT_SOURCE_DIR}/proto)
set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${gen_dir}/foxglove)
set(proto_files "")
set(proto_sources "")
foreach(name ${foxglove_protos})
  list(APPEND proto_files ${proto_dir}/foxglove/${name}.proto)
  list(APPEND proto_sources ${gen_dir}/foxglove/${name}.pb.cc)
endforeach()
set(descriptor_set ${gen_dir}/foxglove_schemas.desc)
set(descriptor_source ${gen_dir}/foxglove_descriptor_set.cc)
add_custom_command(
  OUTPUT ${proto_sources} ${descriptor_set}
  COMMAND protobuf::protoc --proto_path=${proto_dir} --proto_path=${Protobuf_INCLUDE_DIRS}
          --cpp_out=${gen_dir} --descriptor_set_out=${descriptor_set} --include_imports ${proto_files}
  DEPENDS ${proto_files} protobuf::protoc
  COMMENT "protoc: Foxglove schemas (C++ and FileDescriptorSet)")
add_custom_command(
  OUTPUT ${descriptor_source}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${descriptor_set} -DOUTPUT=${descriptor_source}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_descriptor_set.cmake
  DEPENDS ${descriptor_set} ${CMAKE_CURRENT_SOURCE_DIR}/embed_descriptor_set.cmake
  COMMENT "embedding the Foxglove FileDescriptorSet")
# Generated code: built without our warnings, its headers included as system headers.
add_library(flisp_foxglove_schemas STATIC ${proto_sources} ${descriptor_source})
target_include_directories(flisp_foxglove_schemas SYSTEM PUBLIC ${gen_dir})
target_include_directories(flisp_foxglove_schemas PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(flisp_foxglove_schemas PUBLIC protobuf::libprotobuf)

# HTTP/1.1, WebSocket (RFC 6455) and the Foxglove WebSocket protocol v1 server.
flisp_library(flisp_monitor_web
  SOURCES base64.cc websocket_handshake.cc http_request.cc http_response.cc websocket_frame.cc
          websocket_reader.cc send_queue.cc web_server.cc foxglove_protocol.cc foxglove_server.cc
          topic_rates.cc password_hash.cc session_store.cc operator_api.cc
  LIBS flisp_core Threads::Threads)
target_link_libraries(flisp_monitor_web PRIVATE OpenSSL::Crypto)

# Our IDL types as Foxglove messages (serialized protobuf).
flisp_library(flisp_monitor_web_convert
  SOURCES foxglove_convert.cc point_cloud_downsample.cc monitor_state.cc
  LIBS flisp_foxglove_schemas flisp_point_cloud_utils flisp_msgs flisp_monitor_web)

# The page (web/: plain HTML, CSS and JavaScript, nothing fetched from
# elsewhere), embedded as bytes into flisp_monitor_web_assets.
set(web_dir ${CMAKE_CURRENT_SOURCE_DIR}/web)
set(web_assets_source ${gen_dir}/web_assets.cc)
set(web_asset_specs "/=${web_dir}/index.html" "/monitor.css=${web_dir}/monitor.css"
    "/monitor.js=${web_dir}/monitor.js")
string(REPLACE ";" "|" web_asset_specs "${web_asset_specs}")  # one argument on the command line
add_custom_command(
  OUTPUT ${web_assets_source}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${web_assets_source} "-DASSETS=${web_asset_specs}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_web_assets.cmake
  VERBATIM
  DEPENDS ${web_dir}/index.html ${web_dir}/monitor.css ${web_dir}/monitor.js
          ${CMAKE_CURRENT_SOURCE_DIR}/embed_web_assets.cmake
  COMMENT "embedding the monitor's page")
add_library(flisp_monitor_web_assets STATIC ${web_assets_source})
target_include_directories(flisp_monitor_web_assets PUBLIC ${PROJECT_SOURCE_DIR})

flisp_component(flisp_monitor_web_component
  SOURCES component/monitor_web_params.cc component/monitor_web_component.cc
  LIBS flisp_monitor_web flisp_monitor_web_convert flisp_monitor_web_assets)
