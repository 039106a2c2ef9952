#include "components/recording/replay/topic_selection.h"

#include <fnmatch.h>

#include <map>
#include <stdexcept>

namespace flisp::recording::replay {

namespace {

std::string recorded_names(const std::vector<RecordedTopic>& recorded) {
  std::string names;
  for (const RecordedTopic& topic : recorded) names += (names.empty() ? "" : ", ") + topic.topic;
  return names.empty() ? "(none)" : names;
}

bool matches_any(const std::vector<std::string>& patterns, const std::string& name) {
  for (const std::string& pattern : patterns) {
    if (topic_matches(pattern, name)) return true;
  }
  return false;
}

// Each pattern must match a recorded topic: "--topics os/pionts" is a typo, not
// a wish for silence.
void require_each_matches(const std::vector<std::string>& patterns, const char* what,
                          const std::vector<RecordedTopic>& recorded) {
  for (const std::string& pattern : patterns) {
    bool matched = false;
    for (const RecordedTopic& topic : recorded) matched = matched || topic_matches(pattern, topic.topic);
    if (!matched) {
      throw std::invalid_argument(std::string(what) + " '" + pattern +
                                  "' matches no recorded topic; recorded: " +
                                  recorded_names(recorded));
    }
  }
}

}  // namespace

TopicRename parse_rename(const std::string& text) {
  const auto separator = text.find(":=");
  if (separator == std::string::npos || separator == 0 || separator + 2 == text.size()) {
    throw std::invalid_argument("rename '" + text + "' must be FROM:=TO (e.g. os/points:=lidar/points)");
  }
  return {text.substr(0, separator), text.substr(separator + 2)};
}

bool topic_matches(const std::string& pattern, const std::string& name) {
  return fnmatch(pattern.c_str(), name.c_str(), 0) == 0;
}

std::vector<PlayedTopic> select_topics(const std::vector<RecordedTopic>& recorded,
                                       const TopicFilter& filter) {
  require_each_matches(filter.include, "topic pattern", recorded);
  require_each_matches(filter.exclude, "excluded pattern", recorded);

  std::vector<PlayedTopic> played;
  for (std::size_t i = 0; i < recorded.size(); ++i) {
    const std::string& name = recorded[i].topic;
    if (!filter.include.empty() && !matches_any(filter.include, name)) continue;
    if (matches_any(filter.exclude, name)) continue;
    played.push_back({i, name, recorded[i]});
  }
  if (played.empty()) {
    throw std::invalid_argument("no recorded topic is left to play after the topic patterns and "
                                "exclusions; recorded: " + recorded_names(recorded));
  }

  std::map<std::string, bool> renamed;  // recorded name -> already renamed
  for (const TopicRename& rename : filter.renames) {
    PlayedTopic* target = nullptr;
    for (PlayedTopic& topic : played) {
      if (topic.recorded.topic == rename.from) target = &topic;
    }
    if (target == nullptr) {
      bool is_recorded = false;
      for (const RecordedTopic& topic : recorded) is_recorded = is_recorded || topic.topic == rename.from;
      throw std::invalid_argument(
          "rename '" + rename.from + ":=" + rename.to + "': " +
          (is_recorded ? "'" + rename.from + "' is recorded but not played (topic patterns, exclusions)"
                       : "no recorded topic '" + rename.from + "'; recorded: " + recorded_names(recorded)));
    }
    if (renamed[rename.from]) {
      throw std::invalid_argument("topic '" + rename.from + "' is renamed twice");
    }
    renamed[rename.from] = true;
    target->name = rename.to;
  }

  std::map<std::string, const PlayedTopic*> by_name;
  for (const PlayedTopic& topic : played) {
    const auto [it, inserted] = by_name.emplace(topic.name, &topic);
    if (!inserted) {
      throw std::invalid_argument("recorded topics '" + it->second->recorded.topic + "' and '" +
                                  topic.recorded.topic + "' would both be published as '" +
                                  topic.name + "'; rename one of them");
    }
  }
  return played;
}

}  // namespace flisp::recording::replay
