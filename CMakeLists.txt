cmake_minimum_required(VERSION 3.24)
project(flisp LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
# Debian's VTK (pulled in by PCL's io) names MPI::MPI_C in its targets.
find_package(MPI COMPONENTS C QUIET)
find_package(PCL REQUIRED COMPONENTS common io)
find_package(OpenCV REQUIRED COMPONENTS core imgproc aruco)
find_package(Protobuf REQUIRED)
find_package(Catch2 2 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(embree 3 REQUIRED)
find_package(Threads REQUIRED)

# Warnings apply to our own targets only (generated code is built without them).
set(FLISP_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)

include(CTest)
include(cmake/FlispIdl.cmake)
include(cmake/FlispTargets.cmake)

add_subdirectory(idl)
add_subdirectory(core)
add_subdirectory(components)
add_subdirectory(apps)
add_subdirectory(tests)
