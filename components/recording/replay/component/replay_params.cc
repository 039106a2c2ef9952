#include "components/recording/replay/component/replay_params.h"

#include <set>
#include <stdexcept>

namespace flisp::recording::replay {

void ReplayParams::declare(core::ParameterDeclaration& d) {
  d.field("file", file, "the recording (MCAP; the format is told by the file's first bytes)")
      .non_empty();
  d.field("rate", rate, "speed factor: 2 plays twice as fast as recorded").range(0.001, 1000.0);
  d.field("start_s", start_s, "recording time skipped from its first message [s]").range(0.0, 1e9);
  d.field("duration_s", duration_s, "recording time played from start_s; 0 = to the end [s]")
      .range(0.0, 1e9);
  d.field("loop", loop, "start over at start_s after the end; time runs on across passes");
  d.field("timing", timing, "recorded time that paces the replay").one_of({"log_time", "publish_time"});
  d.field("topics", topics, "recorded topics to play, names or globs (* ? [..]); empty = all");
  d.field("exclude", exclude, "recorded topics not to play, names or globs");
  d.field("rename", rename, "FROM:=TO: play recorded topic FROM as output port TO");
  d.field("outputs", outputs,
          "TOPIC=TYPE (e.g. os/points=flisp::msg::PointCloud): the output ports, declared "
          "without reading the file (flisp check before the recording exists); the file must "
          "then have exactly these topics with these types; empty = every played topic");
  d.field("period_s", period_s,
          "how often due messages are published (a timer; in simulated time on its grid) [s]")
      .range(1e-4, 1.0);
  d.field("at_end", at_end,
          "after the last message: stop ends the process (exit 0) stop_delay_s later, idle keeps "
          "it running")
      .one_of({"stop", "idle"});
  d.field("stop_delay_s", stop_delay_s,
          "at_end stop: time (this component's clock) left to subscribers to handle the last "
          "messages before the process ends [s]")
      .range(0.0, 3600.0);
}

std::string ReplayParams::validate() const {
  try {
    for (const std::string& text : rename) parse_rename(text);
    std::set<std::string> seen;
    for (const DeclaredOutput& output : declared_outputs()) {
      if (!seen.insert(output.topic).second) return "outputs names '" + output.topic + "' twice";
    }
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  if (!outputs.empty() && (!topics.empty() || !exclude.empty())) {
    return "outputs already selects the played topics: give outputs or topics/exclude, not both";
  }
  return "";
}

PlayerOptions ReplayParams::player_options() const {
  PlayerOptions options;
  options.rate = rate;
  options.start_offset_ns = core::seconds_to_ns(start_s);
  options.duration_ns = core::seconds_to_ns(duration_s);
  options.loop = loop;
  options.timing = parse_timing_source(timing);
  return options;
}

TopicFilter ReplayParams::filter() const {
  TopicFilter filter;
  filter.include = topics;
  filter.exclude = exclude;
  for (const std::string& text : rename) filter.renames.push_back(parse_rename(text));
  return filter;
}

std::vector<DeclaredOutput> ReplayParams::declared_outputs() const {
  std::vector<DeclaredOutput> result;
  for (const std::string& text : outputs) result.push_back(parse_declared_output(text));
  return result;
}

}  // namespace flisp::recording::replay
