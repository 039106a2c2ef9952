#include "core/security/security_init.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/security/security_files.h"

extern char** environ;

namespace flisp::core::security {

namespace {

namespace fs = std::filesystem;

struct CommandResult {
  int status = -1;
  std::string output;  // stdout and stderr
};

// Runs `openssl ARGS...`, its stdout and stderr captured through a file (the
// outputs are small, and a file needs no reader thread to avoid a full pipe).
CommandResult run_openssl(const std::vector<std::string>& args, const fs::path& scratch) {
  std::vector<std::string> argv_text{"openssl"};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);

  const std::string log = (scratch / "openssl.log").string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  const int failed = posix_spawnp(&pid, "openssl", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (failed != 0) {
    throw SecurityInitError("cannot run openssl (" + std::string(std::strerror(failed)) +
                            "); install it: apt-get install --no-install-recommends openssl");
  }
  CommandResult result;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  std::ifstream in(log);
  std::ostringstream text;
  text << in.rdbuf();
  result.output = text.str();
  fs::remove(log);
  return result;
}

std::string openssl(const std::string& step, const std::vector<std::string>& args,
                    const fs::path& scratch) {
  const CommandResult result = run_openssl(args, scratch);
  if (result.status != 0) {
    throw SecurityInitError(step + ": openssl " + args.front() + " failed (exit " +
                            std::to_string(result.status) + "): " + result.output);
  }
  return result.output;
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out.flush()) throw SecurityInitError("cannot write " + path.string());
}

// YYYY-MM-DDThh:mm:ss in UTC, `offset_days` from now.
std::string utc_time(int offset_days) {
  const std::time_t t = std::chrono::system_clock::to_time_t(
      std::chrono::system_clock::now() + std::chrono::hours(24) * offset_days);
  std::tm utc{};
  gmtime_r(&t, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", &utc);
  return text;
}

std::string trim(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r' || text.back() == ' ')) text.pop_back();
  return text;
}

// Signs `xml_path` with the CA as S/MIME (clear text, as Fast DDS reads it).
void sign(const std::string& step, const fs::path& xml_path, const fs::path& out,
          const SecurityFiles& files, const fs::path& scratch) {
  openssl(step, {"smime", "-sign", "-text", "-in", xml_path.string(), "-out", out.string(),
                 "-signer", files.ca_certificate, "-inkey", files.ca_private_key},
          scratch);
}

void make_ca(const SecurityInitOptions& options, const SecurityFiles& files, const fs::path& scratch) {
  fs::create_directories(fs::path(files.ca_private_key).parent_path());
  openssl("CA key", {"ecparam", "-name", "prime256v1", "-genkey", "-noout", "-out", files.ca_private_key},
          scratch);
  fs::permissions(files.ca_private_key, fs::perms::owner_read | fs::perms::owner_write);
  openssl("CA certificate",
          {"req", "-x509", "-new", "-sha256", "-key", files.ca_private_key, "-out",
           files.ca_certificate, "-days", std::to_string(options.days), "-subj",
           "/O=FLISP/CN=FLISP CA " + options.name},
          scratch);
}

void make_identity(const SecurityInitOptions& options, const std::string& identity,
                   const SecurityFiles& ca, const fs::path& scratch, std::ostream& log) {
  const SecurityFiles files = security_files(options.dir, identity);
  const fs::path own = fs::path(files.certificate).parent_path();
  fs::create_directories(own);
  const bool existed = fs::exists(files.certificate) && fs::exists(files.private_key);
  if (!existed) {
    openssl(identity + " key",
            {"ecparam", "-name", "prime256v1", "-genkey", "-noout", "-out", files.private_key}, scratch);
    fs::permissions(files.private_key, fs::perms::owner_read | fs::perms::owner_write);
    const std::string request = (scratch / (identity + ".csr")).string();
    openssl(identity + " certificate request",
            {"req", "-new", "-sha256", "-key", files.private_key, "-out", request, "-subj",
             "/O=FLISP/CN=" + identity},
            scratch);
    openssl(identity + " certificate",
            {"x509", "-req", "-sha256", "-in", request, "-CA", ca.ca_certificate, "-CAkey",
             ca.ca_private_key, "-CAcreateserial", "-CAserial", (scratch / "ca.srl").string(),
             "-out", files.certificate, "-days", std::to_string(options.days)},
            scratch);
  }
  std::string subject = trim(openssl(identity + " subject",
                                     {"x509", "-noout", "-subject", "-nameopt", "RFC2253", "-in",
                                      files.certificate},
                                     scratch));
  if (subject.rfind("subject=", 0) == 0) subject = subject.substr(8);
  const fs::path xml = scratch / (identity + "_permissions.xml");
  write_text(xml, permissions_xml(identity, subject, options.domain_id, utc_time(-1),
                                  utc_time(options.days)));
  sign(identity + " permissions", xml, files.permissions, ca, scratch);
  log << "  " << identity << ": " << subject << (existed ? " (kept its key)" : "") << ", "
      << own.string() << "\n";
}

}  // namespace

std::string governance_xml(uint32_t domain_id) {
  const std::string id = std::to_string(domain_id);
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id>)" + id + R"(</id></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>ENCRYPT</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
)";
}

std::string permissions_xml(const std::string& identity, const std::string& subject,
                            uint32_t domain_id, const std::string& not_before,
                            const std::string& not_after) {
  const std::string id = std::to_string(domain_id);
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name=")" + identity + R"(">
      <subject_name>)" + subject + R"(</subject_name>
      <validity>
        <not_before>)" + not_before + R"(</not_before>
        <not_after>)" + not_after + R"(</not_after>
      </validity>
      <allow_rule>
        <domains><id>)" + id + R"(</id></domains>
        <publish><topics><topic>*</topic></topics></publish>
        <subscribe><topics><topic>*</topic></topics></subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
)";
}

void init_security(const SecurityInitOptions& options, std::ostream& log) {
  if (options.identities.empty()) throw SecurityInitError("no identities to make");
  for (const std::string& identity : options.identities) {
    if (identity.empty() || identity.find_first_of("/\\ ,=+<>#;\"") != std::string::npos) {
      throw SecurityInitError("identity '" + identity +
                              "' is not a plain name (letters, digits, '-', '_', '.')");
    }
  }
  const fs::path root(options.dir);
  fs::create_directories(root);
  const fs::path scratch = root / ".init";
  fs::create_directories(scratch);
  const SecurityFiles ca = security_files(options.dir, options.identities.front());
  const bool have_ca = fs::exists(ca.ca_certificate) && fs::exists(ca.ca_private_key);
  if (!have_ca || options.force) {
    if (options.force) fs::remove_all(root / "identities");
    make_ca(options, ca, scratch);
    log << "CA: " << ca.ca_certificate << " (its key: " << ca.ca_private_key
        << "; keep it off the vehicles)\n";
  } else {
    log << "CA: kept " << ca.ca_certificate << "\n";
  }
  const fs::path governance = scratch / "governance.xml";
  write_text(governance, governance_xml(options.domain_id));
  sign("governance", governance, ca.governance, ca, scratch);
  log << "governance: " << ca.governance << " (domain " << options.domain_id << ")\n";
  log << "identities:\n";
  for (const std::string& identity : options.identities) {
    make_identity(options, identity, ca, scratch, log);
  }
  fs::remove_all(scratch);
}

}  // namespace flisp::core::security
