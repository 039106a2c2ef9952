// Opens a recording file of any supported format as a MessageSource, chosen by
// the file's first bytes (not its name).
#pragma once

#include <memory>
#include <string>

#include "components/recording/message_source.h"

namespace flisp::recording::replay {

/// MCAP (magic 89 4D 43 41 50 30 0D 0A) through open_mcap_source(); a ROS 1
/// bag ("#ROSBAG V2.0") through rosbag::open_bag_source() with every
/// importable topic under its bag name without the leading '/'.
/// Throws std::runtime_error naming the file when it cannot be read, is too
/// short, or has neither magic (its first bytes are shown); the readers' own
/// errors (file, offset, record) pass through.
std::unique_ptr<MessageSource> open_recording(const std::string& path);

}  // namespace flisp::recording::replay
