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
# OMPL (the baseline Informed RRT*, components/baseline_planners) ships variables,
# not a target: wrap them, without its /usr/include entries (system headers must
# not become -isystem paths).
find_package(ompl REQUIRED)
if(NOT TARGET ompl::ompl)
  add_library(ompl::ompl INTERFACE IMPORTED)
  set(ompl_own_include_dirs ${OMPL_INCLUDE_DIRS})
  list(REMOVE_ITEM ompl_own_include_dirs /usr/include)
  target_include_directories(ompl::ompl SYSTEM INTERFACE ${ompl_own_include_dirs})
  target_link_libraries(ompl::ompl INTERFACE ${OMPL_LIBRARIES})
endif()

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
