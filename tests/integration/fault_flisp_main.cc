// fault_flisp: `flisp run` and `flisp launch` (the same sources as apps/flisp)
// with the demo components and one test-only component, test/fault_relay, that
// throws from its input handler on its Nth message. `fault_flisp launch` starts
// its processes as `fault_flisp run` (launch runs /proc/self/exe), so the
// supervisor, the runtime's failure handling and the restart are the real
// ones; only the failing component is made up. Used by
// fault_component_throw_test.cc and (its `run`) fault_clock_skew_test.cc.
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>

#include "apps/flisp/commands.h"
#include "core/component.h"
#include "core/component_registry.h"
#include "core/errors.h"
#include "flisp/msg/point_cloud.h"

namespace flisp::test {
namespace {

struct FaultRelayParams {
  int throw_on_message = 40;
  std::string once_file;
  void declare(core::ParameterDeclaration& d) {
    d.field("throw_on_message", throw_on_message, "the input handler throws on this message")
        .range(1, 1000000);
    d.field("once_file", once_file,
            "throw only while this file does not exist, and create it when throwing (so a "
            "restarted process relays without failing again); empty: every run throws");
  }
  std::string validate() const { return ""; }
};

// Relays clouds from `in` to `out`; its input handler throws
// std::runtime_error on message throw_on_message.
class FaultRelay : public core::Component {
 public:
  explicit FaultRelay(core::ComponentContext& context)
      : Component(context), params_(declare_parameters<FaultRelayParams>()) {
    out_ = declare_output<msg::PointCloud>("out");
    declare_input<msg::PointCloud>("in", [this](const core::MessagePtr<msg::PointCloud>& m) {
      if (++received_ == params_.throw_on_message && should_throw()) {
        throw std::runtime_error("injected fault on message " + std::to_string(received_));
      }
      out_.publish(msg::PointCloud(*m));
    });
  }

 private:
  bool should_throw() const {
    if (params_.once_file.empty()) return true;
    if (std::filesystem::exists(params_.once_file)) return false;
    std::ofstream(params_.once_file) << "thrown\n";
    return true;
  }

  FaultRelayParams params_;
  core::Output<msg::PointCloud> out_;
  int received_ = 0;
};

}  // namespace
}  // namespace flisp::test

FLISP_REGISTER_COMPONENT("test/fault_relay", flisp::test::FaultRelay,
                         "test only: relays clouds, throws on its Nth message")

int main(int argc, char** argv) {
  if (argc < 2 || (std::strcmp(argv[1], "run") != 0 && std::strcmp(argv[1], "launch") != 0)) {
    std::cerr << "usage: fault_flisp run|launch ARGS (as flisp run / flisp launch)\n";
    return flisp::apps::kExitUsage;
  }
  const flisp::apps::Args args(argv + 2, argv + argc);
  try {
    return std::strcmp(argv[1], "run") == 0 ? flisp::apps::run_command(args)
                                            : flisp::apps::launch_command(args);
  } catch (const std::exception& error) {
    std::cerr << "fault_flisp " << argv[1] << ": " << error.what() << "\n";
    return flisp::apps::kExitFailure;
  }
}
