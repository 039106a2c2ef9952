// Which type of this build a recorded topic is delivered as: the recorded DDS
// type name ("flisp::msg::PointCloud#<hash>") must name a registered type
// (core/type_info.h) with the same IDL hash, else the bytes would be misread.
#pragma once

#include <string>

#include "components/recording/message_source.h"
#include "core/type_info.h"

namespace flisp::recording::replay {

/// This build's type for `topic`. Throws std::invalid_argument naming the topic
/// when its type is not registered here (listing the known ones), when it
/// carries no IDL hash, or when its hash differs from this build's (the IDL
/// changed since the recording).
const core::TypeInfo& build_type_for(const RecordedTopic& topic);

}  // namespace flisp::recording::replay
