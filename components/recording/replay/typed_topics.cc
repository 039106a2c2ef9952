#include "components/recording/replay/typed_topics.h"

#include <stdexcept>

#include "components/recording/replay/recorded_type.h"

namespace flisp::recording::replay {

DeclaredOutput parse_declared_output(const std::string& text) {
  const auto separator = text.find('=');
  if (separator == std::string::npos || separator == 0 || separator + 1 == text.size()) {
    throw std::invalid_argument("outputs entry '" + text +
                                "' must be TOPIC=TYPE (e.g. os/points=flisp::msg::PointCloud)");
  }
  return {text.substr(0, separator), text.substr(separator + 1)};
}

std::vector<TypedTopic> typed_topics(const std::vector<RecordedTopic>& recorded,
                                     const TopicFilter& filter,
                                     const std::vector<DeclaredOutput>& declared) {
  const std::vector<PlayedTopic> played = select_topics(recorded, filter);
  std::vector<TypedTopic> result;
  if (declared.empty()) {
    for (const PlayedTopic& topic : played) result.push_back({topic, &build_type_for(topic.recorded)});
    return result;
  }
  for (const DeclaredOutput& output : declared) {
    const PlayedTopic* match = nullptr;
    for (const PlayedTopic& topic : played) {
      if (topic.name == output.topic) match = &topic;
    }
    if (match == nullptr) {
      std::string names;
      for (const PlayedTopic& topic : played) names += (names.empty() ? "" : ", ") + topic.name;
      throw std::invalid_argument("outputs declares '" + output.topic +
                                  "', which the recording does not have (after renames it has: " +
                                  names + ")");
    }
    const core::TypeInfo& type = build_type_for(match->recorded);
    if (type.idl_name != output.idl_name) {
      throw std::invalid_argument("outputs declares '" + output.topic + "' as " + output.idl_name +
                                  ", the recording has " + type.idl_name +
                                  (match->recorded.topic == match->name
                                       ? std::string()
                                       : " (recorded as '" + match->recorded.topic + "')"));
    }
    result.push_back({*match, &type});
  }
  return result;
}

}  // namespace flisp::recording::replay
