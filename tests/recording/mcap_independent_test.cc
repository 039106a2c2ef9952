// Files of our MCAP writer read by the MCAP project's own TypeScript readers
// (@mcap/core McapStreamReader and McapIndexedReader, CRCs validated,
// decompression from @mcap/support), message for message against our reader,
// and the DataEnd CRC recomputed by the node script.
#include <catch2/catch.hpp>

#include <filesystem>

#include "tests/recording/independent_check.h"
#include "tests/recording/mcap_test_files.h"
#include "tests/support/child_process.h"

using namespace flisp::recording;

TEST_CASE("@mcap/core reads our files with each compression as our reader does") {
  const auto compression = GENERATE(mcap::Compression::kNone, mcap::Compression::kZstd, mcap::Compression::kLz4);
  const std::string dir = flisp::test::make_temp_dir("mcap-independent");
  const std::string path = dir + "/test.mcap";
  test::write_test_file(path, compression, test::test_messages(500));
  const std::string report = test::check_with_mcap_core(path);
  CHECK_THAT(report, Catch::Contains("OK: 500 messages"));
  std::filesystem::remove_all(dir);
}
