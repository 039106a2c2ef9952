// flisp check DEPLOYMENT: validates a deployment without starting it.
#include <iostream>

#include "apps/flisp/commands.h"
#include "core/deployment.h"
#include "core/deployment_check.h"

namespace flisp::apps {

int check_command(const Args& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0].rfind("-", 0) == 0) {
    std::cout << "usage: flisp check DEPLOYMENT [--ARGUMENT VALUE]...\n"
                 "Checks that every component type exists, every parameter is known and valid,\n"
                 "every input is fed by an output of the same type (or listed in\n"
                 "external_topics) and no two outputs publish one topic, with the deployment's\n"
                 "arguments at their defaults or as given. Exits 1 on a problem.\n";
    return !args.empty() && (args[0] == "--help" || args[0] == "-h") ? kExitOk : kExitUsage;
  }
  const std::vector<std::string> argument_options(args.begin() + 1, args.end());
  const core::DeploymentCheckReport report =
      core::check_deployment(core::load_deployment(args[0], argument_options));
  (report.ok() ? std::cout : std::cerr) << report.brief_report();
  return report.ok() ? kExitOk : kExitFailure;
}

}  // namespace flisp::apps
