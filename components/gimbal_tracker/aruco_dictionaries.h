// OpenCV's predefined ArUco dictionaries by name, without OpenCV in the header.
#pragma once

#include <string>
#include <vector>

namespace flisp::tracker {

/// "DICT_4X4_50", ..., "DICT_ARUCO_ORIGINAL", "DICT_APRILTAG_36h11".
const std::vector<std::string>& aruco_dictionary_names();
/// Number of markers in the named dictionary; throws std::invalid_argument for an unknown name.
int aruco_dictionary_size(const std::string& name);
/// cv::aruco::PREDEFINED_DICTIONARY_NAME of the named dictionary; throws as above.
int aruco_dictionary_id(const std::string& name);

}  // namespace flisp::tracker
