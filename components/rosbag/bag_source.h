// A ROS 1 bag as a flisp::recording::MessageSource: the selected PointCloud2
// and Imu topics (bag_topic_selection.h) as flisp::msg::PointCloud and
// flisp::msg::Imu in CDR, in record-time order, for `flisp bag import` and replay.
//   log_time_ns     = the bag's record time (when rosbag received the message)
//   publish_time_ns = the message's header.stamp
#pragma once

#include <memory>
#include <string>

#include "components/recording/message_source.h"
#include "components/rosbag/bag_reader.h"
#include "components/rosbag/bag_topic_selection.h"

namespace flisp::rosbag {

/// Opens a bag; throws BagError for a malformed bag and std::invalid_argument
/// for a selection the bag cannot satisfy. next() throws BagError naming the
/// file, the record and the byte of a message that does not decode.
std::unique_ptr<recording::MessageSource> open_bag_source(const std::string& path,
                                                           const BagTopicSelection& selection,
                                                           const BagLimits& limits = {});

/// The same over a bag already open (tests, fuzzing).
std::unique_ptr<recording::MessageSource> open_bag_source(BagReader bag, const BagTopicSelection& selection);

}  // namespace flisp::rosbag
