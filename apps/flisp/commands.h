// The subcommands of `flisp`. Each takes the arguments after its name and
// returns the process exit status.
#pragma once

#include <string>
#include <vector>

namespace flisp::apps {

using Args = std::vector<std::string>;

int check_command(const Args& args);
int run_command(const Args& args);
int launch_command(const Args& args);
int topic_command(const Args& args);
int bench_command(const Args& args);
int component_command(const Args& args);
int plan_command(const Args& args);
int bag_command(const Args& args);
int record_command(const Args& args);
int info_command(const Args& args);
int replay_command(const Args& args);
int security_command(const Args& args);

/// Exit statuses shared by the subcommands.
constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitUsage = 2;

}  // namespace flisp::apps
