// flisp: the command-line entry point. Dispatches to one subcommand.
#include <cstring>
#include <exception>
#include <iostream>

#include "apps/flisp/commands.h"
#include "core/errors.h"

namespace {

struct Subcommand {
  const char* name;
  int (*run)(const flisp::apps::Args&);
  const char* summary;
};

const Subcommand kSubcommands[] = {
    {"check", flisp::apps::check_command, "validate a deployment file"},
    {"run", flisp::apps::run_command, "run one process of a deployment"},
    {"launch", flisp::apps::launch_command, "start and supervise the processes of a deployment"},
    {"topic", flisp::apps::topic_command, "list, echo, hz, info: inspect live topics"},
    {"component", flisp::apps::component_command, "list, describe: registered component types"},
    {"bench", flisp::apps::bench_command, "transport, ugv: benchmarks"},
    {"plan", flisp::apps::plan_command, "plan the UGV path on one LiDAR frame (PCD file)"},
    {"bag", flisp::apps::bag_command, "info, check, import: ROS 1 bags (the paper's dataset)"},
    {"record", flisp::apps::record_command, "record live topics into MCAP; --recover a killed recording"},
    {"info", flisp::apps::info_command, "topics, counts, duration of a recording (MCAP, ROS 1 bag)"},
    {"replay", flisp::apps::replay_command, "publish a recording's topics at their recorded timing"},
    {"security", flisp::apps::security_command, "init: DDS Security CA, identities and permissions"},
};

void print_usage() {
  std::cerr << "usage: flisp <command> [args]\n\ncommands:\n";
  for (const Subcommand& sub : kSubcommands) {
    std::cerr << "  " << sub.name << std::string(12 - std::strlen(sub.name), ' ') << sub.summary
              << "\n";
  }
  std::cerr << "\n'flisp <command> --help' describes a command.\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
    print_usage();
    return argc < 2 ? flisp::apps::kExitUsage : flisp::apps::kExitOk;
  }
  const flisp::apps::Args args(argv + 2, argv + argc);
  for (const Subcommand& sub : kSubcommands) {
    if (std::strcmp(argv[1], sub.name) != 0) continue;
    try {
      return sub.run(args);
    } catch (const flisp::core::ConfigError& error) {
      std::cerr << "flisp " << sub.name << ": " << error.what() << "\n";
      return flisp::apps::kExitFailure;
    } catch (const std::exception& error) {
      std::cerr << "flisp " << sub.name << ": error: " << error.what() << "\n";
      return flisp::apps::kExitFailure;
    }
  }
  std::cerr << "flisp: unknown command '" << argv[1] << "'\n\n";
  print_usage();
  return flisp::apps::kExitUsage;
}
