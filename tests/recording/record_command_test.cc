// `flisp record` and `flisp info` against a running deployment (`flisp run` of
// the demo's LiDAR producer), as users run them: counts that agree end to end,
// files the MCAP project's own readers accept, and a recorder killed with
// SIGKILL whose complete chunks survive and which `--recover` repairs.
// DDS domains 211, 212 and 213.
#include <catch2/catch.hpp>

#include <signal.h>

#include <filesystem>
#include <regex>

#include "components/recording/mcap_error.h"
#include "components/recording/mcap_info.h"
#include "components/recording/mcap_source.h"
#include "tests/recording/independent_check.h"
#include "tests/support/child_process.h"

using flisp::test::ChildProcess;
using namespace std::chrono_literals;
using namespace flisp::recording;

namespace {

std::string deployment(int domain) {
  return "name: record_test\n"
         "domain_id: " + std::to_string(domain) + "\n"
         "transport: {interfaces: [127.0.0.1]}\n"
         "processes:\n"
         "  - name: producer\n"
         "    components:\n"
         "      - {name: lidar, type: demo/synthetic_cloud_source, params: {rate_hz: 10, rows: 16, columns: 512}, remap: {cloud: lidar/points}}\n";
}

struct Run {
  int status;
  std::string output;
};

Run flisp_tool(const std::vector<std::string>& args) {
  std::vector<std::string> argv{flisp::test::flisp_program()};
  argv.insert(argv.end(), args.begin(), args.end());
  ChildProcess tool(argv);
  const int status = tool.wait_exit(120s);
  return {status, tool.output()};
}

uint64_t read_count(const std::string& text, const std::string& pattern) {
  std::smatch match;
  if (!std::regex_search(text, match, std::regex(pattern))) return UINT64_MAX;
  return std::stoull(match[1]);
}

uint64_t count_messages(const std::string& path, const std::string& topic) {
  auto source = open_mcap_source(path);
  RecordedMessage m;
  uint64_t n = 0;
  while (source->next(m)) {
    if (source->topics()[m.topic_index].topic != topic) continue;
    REQUIRE(m.data.size() > 4);
    CHECK(m.data[1] == 0x01);  // CDR little-endian encapsulation, as on the wire
    ++n;
  }
  return n;
}

}  // namespace

TEST_CASE("flisp record records a deployment started after it; counts agree with flisp info") {
  const std::string dir = flisp::test::make_temp_dir("flisp-record");
  const std::string config = dir + "/deployment.yaml";
  const std::string file = dir + "/run.mcap";
  flisp::test::write_file(config, deployment(211));
  const std::string flisp = flisp::test::flisp_program();

  // The recorder first: the topic appears later and is picked up.
  ChildProcess recorder({flisp, "record", "-a", "--exclude", "flisp/*", "--deployment", config, "-o", file,
                         "--compression", "lz4", "--chunk-size", "256K"});
  REQUIRE(recorder.wait_for_output("writing " + file, 30s));
  ChildProcess producer({flisp, "run", config, "--process", "producer"});
  INFO("flisp record printed:\n" << recorder.output());
  REQUIRE(recorder.wait_for_output(R"(lidar/points \d+/([3-9]\d|\d{3,})/)", 60s));
  recorder.send_signal(SIGINT);
  REQUIRE(recorder.wait_exit(30s) == 0);
  producer.send_signal(SIGTERM);
  CHECK(producer.wait_exit(15s) == 0);

  const std::string out = recorder.output();
  const uint64_t received = read_count(out, R"(lidar/points: received (\d+))");
  const uint64_t written = read_count(out, R"(lidar/points: received \d+, written (\d+))");
  CHECK(read_count(out, R"(lidar/points: received \d+, written \d+, dropped (\d+))") == 0);
  CHECK(received == written);
  CHECK(written >= 30);
  CHECK(out.find("flisp/health:") == std::string::npos);  // excluded

  const Run info = flisp_tool({"info", file});
  INFO("flisp info printed:\n" << info.output);
  REQUIRE(info.status == 0);
  CHECK(read_count(info.output, R"(lidar/points +(\d+) msgs)") == written);
  CHECK(read_count(info.output, R"(lidar/points: received=\d+ written=(\d+) dropped=0)") == written);
  CHECK_THAT(info.output, Catch::Contains("chunks:") && Catch::Contains("lz4:"));
  CHECK_THAT(info.output, Catch::Contains("flisp::msg::PointCloud [cdr]"));  // the schema: the IDL name
  CHECK(read_count(info.output, R"(topics: +(\d+))") == 1);
  const double rate = std::stod(std::regex_replace(info.output, std::regex(R"([\s\S]*lidar/points +\d+ msgs +([0-9.]+) Hz[\s\S]*)"), "$1"));
  CHECK(rate == Approx(10.0).margin(2.0));
  CHECK(flisp_tool({"info", file, "--verify"}).status == 0);
  CHECK(count_messages(file, "lidar/points") == written);
  CHECK_THAT(test::check_with_mcap_core(file), Catch::Contains("OK: " + std::to_string(written) + " messages"));

  std::filesystem::remove_all(dir);
  flisp::test::clean_dds_shared_memory();
}

TEST_CASE("a recorder killed with SIGKILL leaves its complete chunks; --recover rebuilds the file") {
  const std::string dir = flisp::test::make_temp_dir("flisp-record-kill");
  const std::string config = dir + "/deployment.yaml";
  const std::string file = dir + "/killed.mcap";
  flisp::test::write_file(config, deployment(212));
  const std::string flisp = flisp::test::flisp_program();

  ChildProcess producer({flisp, "run", config, "--process", "producer"});
  ChildProcess recorder({flisp, "record", "lidar/*", "--deployment", config, "-o", file, "--compression", "zstd",
                         "--chunk-size", "64K"});
  INFO("flisp record printed:\n" << recorder.output());
  REQUIRE(recorder.wait_for_output(R"(lidar/points \d+/([4-9]\d|\d{3,})/)", 60s));
  recorder.send_signal(SIGKILL);
  REQUIRE(recorder.wait_exit(10s) == 128 + SIGKILL);
  producer.send_signal(SIGTERM);
  CHECK(producer.wait_exit(15s) == 0);

  // Not closed: no summary, so the source refuses and info scans.
  CHECK_THROWS_WITH(open_mcap_source(file), Catch::Contains("flisp record --recover"));
  const Run scanned = flisp_tool({"info", file});
  INFO("flisp info printed:\n" << scanned.output);
  REQUIRE(scanned.status == 0);
  CHECK_THAT(scanned.output, Catch::Contains("no summary"));
  const uint64_t scanned_count = read_count(scanned.output, R"(lidar/points +(\d+) msgs)");
  CHECK(scanned_count >= 20);  // chunks of 64 KiB hold about 4 clouds of 16x512: many are complete

  const Run recovered = flisp_tool({"record", "--recover", file});
  INFO("flisp record --recover printed:\n" << recovered.output);
  REQUIRE(recovered.status == 0);
  const uint64_t kept = read_count(recovered.output, R"(chunks, (\d+) messages)");
  CHECK(kept == scanned_count);  // every message in a complete chunk is kept
  CHECK(count_messages(file, "lidar/points") == kept);
  const Run info = flisp_tool({"info", file});
  CHECK_THAT(info.output, Catch::Contains("figures from the summary"));
  CHECK(read_count(info.output, R"(lidar/points +(\d+) msgs)") == kept);
  test::check_with_mcap_core(file);

  std::filesystem::remove_all(dir);
  flisp::test::clean_dds_shared_memory();
}

TEST_CASE("flisp record --split-duration writes indexed files that together hold every message") {
  const std::string dir = flisp::test::make_temp_dir("flisp-record-split");
  const std::string config = dir + "/deployment.yaml";
  flisp::test::write_file(config, deployment(213));
  const std::string flisp = flisp::test::flisp_program();

  ChildProcess producer({flisp, "run", config, "--process", "producer"});
  ChildProcess recorder({flisp, "record", "lidar/points", "--deployment", config, "-o", dir + "/split.mcap",
                         "--split-duration", "1", "--compression", "none"});
  INFO("flisp record printed:\n" << recorder.output());
  REQUIRE(recorder.wait_for_output(R"(lidar/points \d+/([4-9]\d|\d{3,})/)", 60s));
  recorder.send_signal(SIGTERM);
  REQUIRE(recorder.wait_exit(30s) == 0);
  producer.send_signal(SIGTERM);
  CHECK(producer.wait_exit(15s) == 0);

  const uint64_t written = read_count(recorder.output(), R"(lidar/points: received \d+, written (\d+))");
  uint64_t total = 0;
  std::size_t files = 0;
  for (; std::filesystem::exists(dir + "/split_" + std::to_string(files) + ".mcap"); ++files) {
    const std::string file = dir + "/split_" + std::to_string(files) + ".mcap";
    const uint64_t in_file = count_messages(file, "lidar/points");
    total += in_file;
    const RecordingInfo info = read_mcap_info(file, false);
    CHECK((info.end_time_ns - info.start_time_ns) < 1'000'000'000);  // each file spans under a second
    CHECK_THAT(recorder.output(), Catch::Contains(file));
    test::check_with_mcap_core(file);
  }
  CHECK(files >= 4);
  CHECK(total == written);

  std::filesystem::remove_all(dir);
  flisp::test::clean_dds_shared_memory();
}

TEST_CASE("flisp record and info refuse bad arguments and files clearly") {
  const std::string dir = flisp::test::make_temp_dir("flisp-record-args");
  const Run no_topics = flisp_tool({"record"});
  CHECK(no_topics.status == 2);
  CHECK_THAT(no_topics.output, Catch::Contains("name topics to record, or -a for all"));
  const Run bad_compression = flisp_tool({"record", "-a", "--compression", "bz2"});
  CHECK(bad_compression.status == 2);
  CHECK_THAT(bad_compression.output, Catch::Contains("compression 'bz2' must be zstd, lz4 or none"));
  CHECK(flisp_tool({"record", "-a", "--chunk-size", "12Q"}).status == 2);
  flisp::test::write_file(dir + "/x.mcap", "not a recording");
  const Run info = flisp_tool({"info", dir + "/x.mcap"});
  CHECK(info.status == 1);
  CHECK_THAT(info.output, Catch::Contains("not a recording this version reads"));
  const Run recover = flisp_tool({"record", "--recover", dir + "/x.mcap"});
  CHECK(recover.status == 1);
  CHECK_THAT(recover.output, Catch::Contains("offset 0: not an MCAP file"));
  std::filesystem::remove_all(dir);
}
