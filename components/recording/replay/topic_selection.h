// Which recorded topics a replay publishes, and under which names: include
// patterns, exclusions and renames, resolved once against a recording's topics.
//
//   TopicFilter filter;
//   filter.include = {"os/*"};
//   filter.exclude = {"os/imu_raw"};
//   filter.renames = {parse_rename("os/points:=lidar/points")};
//   std::vector<PlayedTopic> played = select_topics(source.topics(), filter);
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "components/recording/message_source.h"

namespace flisp::recording::replay {

/// A rename "from:=to": the recorded topic `from` is published as `to`.
struct TopicRename {
  std::string from;
  std::string to;
};

/// Parses "from:=to"; throws std::invalid_argument naming the text when it has
/// no ":=" or an empty side.
TopicRename parse_rename(const std::string& text);

/// Patterns are shell globs (fnmatch without flags: `*` also matches `/`,
/// `?`, `[...]`); a name without wildcards matches only itself.
struct TopicFilter {
  std::vector<std::string> include;  ///< recorded topics to play; empty = all
  std::vector<std::string> exclude;  ///< recorded topics not to play (after include)
  std::vector<TopicRename> renames;  ///< by recorded name
};

/// One topic the replay publishes.
struct PlayedTopic {
  std::size_t source_index = 0;  ///< index into MessageSource::topics()
  std::string name;              ///< the name it is published under (renamed or recorded)
  RecordedTopic recorded;        ///< as recorded
};

/// The played topics in the recording's order. Throws std::invalid_argument,
/// naming the pattern and the recorded topics, when an include or exclude
/// pattern or a rename's `from` matches no recorded topic (a typo would
/// otherwise silently play something else), when a rename names a topic that
/// is not played, when two played topics end up with one name, or when nothing
/// is left to play.
std::vector<PlayedTopic> select_topics(const std::vector<RecordedTopic>& recorded,
                                       const TopicFilter& filter);

/// Whether `name` matches the glob `pattern` (the rule above).
bool topic_matches(const std::string& pattern, const std::string& name);

}  // namespace flisp::recording::replay
