// OpenCV's predefined ArUco dictionaries by name, without OpenCV in the header:
// the simulated gimbal camera draws the markers the gimbal tracker detects.
#pragma once

#include <string>
#include <vector>

namespace flisp::aruco {

/// "DICT_4X4_50", ..., "DICT_ARUCO_ORIGINAL", "DICT_APRILTAG_36h11", ...
const std::vector<std::string>& aruco_dictionary_names();
/// Number of markers in the named dictionary; throws std::invalid_argument for an unknown name.
int aruco_dictionary_size(const std::string& name);
/// OpenCV's cv::aruco::PREDEFINED_DICTIONARY_NAME value of the named dictionary.
int aruco_dictionary_id(const std::string& name);

}  // namespace flisp::aruco
