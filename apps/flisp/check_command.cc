// flisp check DEPLOYMENT: validates a deployment without starting it.
#include <iostream>

#include "apps/flisp/commands.h"
#include "core/deployment.h"
#include "core/deployment_check.h"

namespace flisp::apps {

int check_command(const Args& args) {
  if (args.size() != 1 || args[0] == "--help" || args[0] == "-h") {
    std::cout << "usage: flisp check DEPLOYMENT\n"
                 "Checks that every component type exists, every parameter is known and valid,\n"
                 "every input is fed by an output of the same type (or listed in\n"
                 "external_topics) and no two outputs publish one topic. Exits 1 on a problem.\n";
    return args.size() == 1 ? kExitOk : kExitUsage;
  }
  const core::DeploymentCheckReport report = core::check_deployment(core::load_deployment(args[0]));
  (report.ok() ? std::cout : std::cerr) << report.brief_report();
  return report.ok() ? kExitOk : kExitFailure;
}

}  // namespace flisp::apps
