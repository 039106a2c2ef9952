// The played topics of a replay component with this build's type for each:
// what it declares as output ports and deserializes into.
#pragma once

#include <string>
#include <vector>

#include "components/recording/replay/topic_selection.h"
#include "core/type_info.h"

namespace flisp::recording::replay {

/// An output declared before the recording is read: "os/points" of
/// "flisp::msg::PointCloud".
struct DeclaredOutput {
  std::string topic;     ///< published name (after renames)
  std::string idl_name;  ///< scoped IDL name of its type
};

/// Parses "TOPIC=TYPE"; throws std::invalid_argument naming the entry.
DeclaredOutput parse_declared_output(const std::string& text);

struct TypedTopic {
  PlayedTopic played;
  const core::TypeInfo* type = nullptr;  ///< this build's (never null)
};

/// select_topics(recorded, filter), each with build_type_for() of its recorded
/// type. With `declared` non-empty, exactly the declared topics, in the
/// declared order: each must be played (after renames) with the declared type.
/// Throws std::invalid_argument naming the topic and what differs.
std::vector<TypedTopic> typed_topics(const std::vector<RecordedTopic>& recorded,
                                     const TopicFilter& filter,
                                     const std::vector<DeclaredOutput>& declared);

}  // namespace flisp::recording::replay
