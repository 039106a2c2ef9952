#include "tests/recording/independent_check.h"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>

#include "tests/support/child_process.h"

namespace flisp::recording::test {

using namespace std::chrono_literals;

std::string check_with_mcap_core(const std::string& mcap_path) {
  const std::string node_dir = flisp::test::source_path("tests/node");
  if (!std::filesystem::is_directory(node_dir + "/node_modules/@mcap/core")) {
    FAIL("the independent MCAP reader is not installed: run `npm ci --prefix tests/node` in the source tree");
  }
  const char* build_dir = std::getenv("FLISP_BUILD_DIR");
  REQUIRE(build_dir != nullptr);
  flisp::test::ChildProcess dump({std::string(build_dir) + "/tests/recording/mcap_dump", mcap_path});
  const int dump_status = dump.wait_exit(120s);
  INFO("mcap_dump " << mcap_path << ": " << dump.output().substr(0, 2000));
  REQUIRE(dump_status == 0);
  const std::string dump_path = mcap_path + ".dump.txt";
  flisp::test::write_file(dump_path, dump.output());

  flisp::test::ChildProcess node({"/usr/bin/node", node_dir + "/check_mcap.mjs", mcap_path, dump_path});
  const int node_status = node.wait_exit(120s);
  INFO("node check_mcap.mjs printed:\n" << node.output());
  REQUIRE(node_status == 0);
  REQUIRE(node.output().find(": OK: ") != std::string::npos);
  std::filesystem::remove(dump_path);
  return node.output();
}

}  // namespace flisp::recording::test
