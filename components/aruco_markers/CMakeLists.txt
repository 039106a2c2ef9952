# OpenCV's ArUco dictionaries by name (no OpenCV in the header), shared by the
# simulated gimbal camera (sim_gimbal) that draws markers and the gimbal tracker
# that detects them.
flisp_library(flisp_aruco_markers SOURCES aruco_dictionaries.cc)
target_link_libraries(flisp_aruco_markers PRIVATE opencv_core opencv_aruco)
