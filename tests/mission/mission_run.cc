#include "tests/mission/mission_run.h"

#include <chrono>
#include <fstream>
#include <sstream>

#include "tests/support/child_process.h"

namespace flisp::test {

MissionRun run_mission(const std::string& verb, const std::string& mission,
                       const std::string& world, int domain,
                       const std::vector<std::string>& extra) {
  const std::string summary = make_temp_dir("mission-" + world) + "/summary.json";
  std::vector<std::string> command{flisp_program(), verb,
                                   source_path("config/missions/" + mission), "--world",
                                   source_path("config/worlds/" + world + ".yaml"), "--domain",
                                   std::to_string(domain), "--summary", summary};
  command.insert(command.end(), extra.begin(), extra.end());
  ChildProcess child(command);
  MissionRun run;
  run.exit_status = child.wait_exit(std::chrono::minutes(20));
  run.output = child.output();
  std::ifstream in(summary);
  std::stringstream text;
  text << in.rdbuf();
  run.summary_text = text.str();
  if (!run.summary_text.empty()) run.summary = core::parse_json(run.summary_text);
  return run;
}

}  // namespace flisp::test
