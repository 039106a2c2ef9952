// Parameters of the recording/replay component (docs/components/replay.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "components/recording/replay/player.h"
#include "components/recording/replay/topic_selection.h"
#include "components/recording/replay/typed_topics.h"
#include "core/parameters.h"

namespace flisp::recording::replay {

struct ReplayParams {
  std::string file;
  double rate = 1.0;
  double start_s = 0.0;
  double duration_s = 0.0;
  bool loop = false;
  std::string timing = "log_time";
  std::vector<std::string> topics;
  std::vector<std::string> exclude;
  std::vector<std::string> rename;
  std::vector<std::string> outputs;
  double period_s = 0.005;
  std::string at_end = "stop";
  double stop_delay_s = 0.5;

  void declare(core::ParameterDeclaration& d);
  /// Cross-field checks and the syntax of rename and outputs entries.
  std::string validate() const;

  PlayerOptions player_options() const;
  TopicFilter filter() const;
  std::vector<DeclaredOutput> declared_outputs() const;
};

}  // namespace flisp::recording::replay
