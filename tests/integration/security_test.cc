// DDS Security as a deployment turns it on: `flisp security init` makes the
// files (checked with openssl, the independent implementation); two secured
// processes on hosts ugv and gcs exchange clouds; a participant without
// credentials, or with credentials from another CA, can neither read the topic
// nor inject clouds the consumer accepts; a capture of the UDP traffic holds
// no plaintext of a payload string that an unsecured run shows in clear.
// DDS domains 206 (secured), 207 (the same deployment without security).
#include <catch2/catch.hpp>

#include <signal.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "tests/support/child_process.h"
#include "tests/support/tcpdump_capture.h"

using flisp::test::ChildProcess;
using namespace std::chrono_literals;

namespace {

// A frame id no other traffic carries: what the capture looks for.
constexpr const char* kSecretFrame = "flisp-secret-frame-4711";

// Producer on ugv, consumer on gcs (both on this machine), UDP only on
// loopback so that every sample crosses the captured interface. `security`
// is the deployment's security block, or "" for none.
std::string deployment(int domain, const std::string& security) {
  return "name: secure_demo\n"
         "domain_id: " + std::to_string(domain) + "\n"
         "transport: {shared_memory: false, interfaces: [127.0.0.1], peers: [127.0.0.1],\n"
         "            multicast_discovery: false}\n" +
         security +
         "hosts:\n"
         "  - {name: ugv, address: 127.0.0.1}\n"
         "  - {name: gcs, address: 127.0.0.1}\n"
         "processes:\n"
         "  - name: producer\n"
         "    host: ugv\n"
         "    components:\n"
         "      - {name: lidar, type: demo/synthetic_cloud_source,\n"
         "         params: {rate_hz: 5, rows: 16, columns: 128, frame_id: " + kSecretFrame + "},\n"
         "         remap: {cloud: lidar/points}}\n"
         "  - name: consumer\n"
         "    host: gcs\n"
         "    components:\n"
         "      - {name: monitor, type: demo/cloud_monitor, params: {report_period_s: 0.5},\n"
         "         remap: {cloud: lidar/points}}\n"
         "  - name: intruder\n"
         "    host: gcs\n"
         "    components:\n"
         "      - {name: fake, type: demo/synthetic_cloud_source,\n"
         "         params: {rate_hz: 50, rows: 8, columns: 8}, remap: {cloud: lidar/points}}\n";
}

std::string security_block(const std::string& dir) {
  return "security: {enabled: true, dir: " + dir + "}\n";
}

struct Tool {
  int status;
  std::string output;
};

Tool run(const std::vector<std::string>& args, std::chrono::seconds timeout = 60s) {
  std::vector<std::string> argv{flisp::test::flisp_program()};
  argv.insert(argv.end(), args.begin(), args.end());
  ChildProcess child(argv);
  const int status = child.wait_exit(timeout);
  return {status, child.output()};
}

int shell(const std::string& command) { return std::system((command + " > /dev/null 2>&1").c_str()); }

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The consumer's reports over ~2 s once it reports clouds of the producer's size.
std::string consumer_reports_with(ChildProcess& consumer) {
  REQUIRE(consumer.wait_for_output(R"(clouds: [1-9]\d* in the last period, \d+ in all; last 16x128)", 40s));
  const std::size_t before = consumer.output().size();
  REQUIRE(flisp::test::wait_until(
      [&] { return consumer.count_matches("clouds: ") >= 4 && consumer.output().size() > before; }, 10s));
  std::this_thread::sleep_for(2s);
  return consumer.output().substr(before);
}

}  // namespace

TEST_CASE("flisp security init makes a CA, identities and signed documents openssl accepts",
          "[security]") {
  REQUIRE(shell("command -v openssl") == 0);
  const std::string dir = flisp::test::make_temp_dir("flisp-security-init");
  const std::string file = dir + "/deployment.yaml";
  flisp::test::write_file(file, deployment(206, security_block("keys")));
  const Tool init = run({"security", "init", file});
  INFO(init.output);
  REQUIRE(init.status == 0);
  const std::string keys = dir + "/keys";
  for (const char* identity : {"ugv", "gcs", "operator"}) {
    const std::string own = keys + "/identities/" + identity;
    CHECK(shell("openssl verify -CAfile " + keys + "/ca.pem " + own + "/cert.pem") == 0);
    CHECK(shell("openssl smime -verify -in " + own + "/permissions.p7s -CAfile " + keys +
                "/ca.pem -out /dev/null") == 0);
    CHECK(read_all(own + "/permissions.p7s").find(std::string("<subject_name>CN=") + identity +
                                                  ",O=FLISP</subject_name>") != std::string::npos);
    const auto key_perms = std::filesystem::status(own + "/key.pem").permissions();
    CHECK((key_perms & (std::filesystem::perms::group_all | std::filesystem::perms::others_all)) ==
          std::filesystem::perms::none);
  }
  CHECK(shell("openssl smime -verify -in " + keys + "/governance.p7s -CAfile " + keys +
              "/ca.pem -out /dev/null") == 0);
  CHECK(read_all(keys + "/governance.p7s").find("<domains><id>206</id></domains>") != std::string::npos);

  // Again: the CA and keys are kept; --force makes new ones.
  const std::string ca = read_all(keys + "/ca.pem");
  const std::string ugv_key = read_all(keys + "/identities/ugv/key.pem");
  REQUIRE(run({"security", "init", file}).status == 0);
  CHECK(read_all(keys + "/ca.pem") == ca);
  CHECK(read_all(keys + "/identities/ugv/key.pem") == ugv_key);
  REQUIRE(run({"security", "init", file, "--force"}).status == 0);
  CHECK(read_all(keys + "/ca.pem") != ca);
  CHECK(read_all(keys + "/identities/ugv/key.pem") != ugv_key);

  // A process whose identity has no files says which file is missing.
  std::filesystem::remove(keys + "/identities/gcs/cert.pem");
  const Tool consumer = run({"run", file, "--process", "consumer"}, 30s);
  CHECK(consumer.status != 0);
  CHECK_THAT(consumer.output, Catch::Contains("identity 'gcs' has no certificate"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("secured processes exchange clouds; outsiders neither read nor inject", "[security]") {
  const std::string dir = flisp::test::make_temp_dir("flisp-security");
  const std::string secured = dir + "/secured.yaml";
  const std::string open = dir + "/open.yaml";              // the same, no security
  const std::string foreign = dir + "/foreign.yaml";        // credentials of another CA
  flisp::test::write_file(secured, deployment(206, security_block("keys")));
  flisp::test::write_file(open, deployment(206, ""));
  flisp::test::write_file(foreign, deployment(206, security_block("other_keys")));
  REQUIRE(run({"security", "init", secured}).status == 0);
  REQUIRE(run({"security", "init", foreign}).status == 0);
  const std::string flisp = flisp::test::flisp_program();

  ChildProcess consumer({flisp, "run", secured, "--process", "consumer"});
  ChildProcess producer({flisp, "run", secured, "--process", "producer"});
  {
    ChildProcess open_intruder({flisp, "run", open, "--process", "intruder"});
    ChildProcess foreign_intruder({flisp, "run", foreign, "--process", "intruder"});
    // 50 Hz of 8x8 clouds beside the producer's 5 Hz: accepted, nearly every
    // report's last cloud would be one of them.
    const std::string reports = consumer_reports_with(consumer);
    INFO(reports);
    CHECK(reports.find("last 8x8") == std::string::npos);
    CHECK(reports.find("last 16x128") != std::string::npos);
  }

  // The tools' identity reads the topic; without credentials, or with another
  // CA's, nothing is discovered.
  const Tool reader = run({"topic", "echo", "lidar/points", "--count", "1", "--deployment", secured});
  INFO(reader.output);
  CHECK(reader.status == 0);
  CHECK_THAT(reader.output, Catch::Contains(kSecretFrame));
  for (const std::string& outsider : {open, foreign}) {
    const Tool denied = run({"topic", "echo", "lidar/points", "--count", "1", "--deployment", outsider});
    INFO(outsider << ":\n" << denied.output);
    CHECK(denied.status != 0);
    CHECK(denied.output.find(kSecretFrame) == std::string::npos);
  }
  producer.send_signal(SIGTERM);
  consumer.send_signal(SIGTERM);
  CHECK(producer.wait_exit(15s) == 0);
  CHECK(consumer.wait_exit(15s) == 0);
  std::filesystem::remove_all(dir);
}

TEST_CASE("with security the wire carries no plaintext of a payload", "[security]") {
  {
    INFO("this test needs tcpdump (Debian package tcpdump) and root or CAP_NET_RAW");
    REQUIRE(shell("command -v tcpdump") == 0);
  }
  const std::string dir = flisp::test::make_temp_dir("flisp-security-wire");
  const std::string flisp = flisp::test::flisp_program();
  // Fast DDS's ports of a domain: 7400 + 250 * domain and up (user and meta traffic).
  const auto capture = [&](int domain, const std::string& security) {
    const std::string file = dir + "/d" + std::to_string(domain) + ".yaml";
    flisp::test::write_file(file, deployment(domain, security));
    if (!security.empty()) REQUIRE(run({"security", "init", file}).status == 0);
    const int base = 7400 + 250 * domain;
    const std::string pcap = dir + "/d" + std::to_string(domain) + ".pcap";
    flisp::test::TcpdumpCapture tcpdump(
        pcap, "udp portrange " + std::to_string(base) + "-" + std::to_string(base + 249));
    if (!tcpdump.wait_listening(20s)) FAIL("tcpdump did not start: " << tcpdump.log());
    {
      ChildProcess consumer({flisp, "run", file, "--process", "consumer"});
      ChildProcess producer({flisp, "run", file, "--process", "producer"});
      REQUIRE(consumer.wait_for_output(R"(clouds: [1-9]\d* in the last period, \d+ in all; last 16x128)", 40s));
      REQUIRE(consumer.wait_for_output(R"(clouds: [1-9]\d* in the last period, [1-9]\d+ in all)", 20s));
    }
    REQUIRE(tcpdump.stop() == 0);
    return read_all(pcap);
  };
  const std::string clear = capture(207, "");
  const std::string secured = capture(206, security_block("keys"));
  CHECK(clear.size() > 10000);
  CHECK(secured.size() > 10000);
  CHECK(clear.find(kSecretFrame) != std::string::npos);   // the control: it is there in clear
  CHECK(secured.find(kSecretFrame) == std::string::npos);
  CHECK(secured.find("lidar/points") == std::string::npos);  // discovery is encrypted too
  std::filesystem::remove_all(dir);
}
