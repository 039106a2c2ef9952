// flisp security init DEPLOYMENT [--dir DIR] [--days N] [--force] [--identity NAME]...
// Makes the DDS Security files of a deployment (core/security/, docs/security.md):
// a CA, one identity per host of the deployment and one for the tools.
#include <iostream>
#include <set>
#include <string>
#include <vector>

#include "apps/flisp/commands.h"
#include "apps/flisp/number_option.h"
#include "core/deployment.h"
#include "core/security/security_files.h"
#include "core/security/security_init.h"

namespace flisp::apps {

namespace {

const char* kUsage =
    "usage: flisp security init DEPLOYMENT [--dir DIR] [--days N] [--force] [--identity NAME]...\n"
    "Makes the DDS Security files the deployment's `security: {enabled: true, dir: DIR}`\n"
    "loads (docs/security.md), with the openssl command:\n"
    "  DIR/ca.pem, DIR/ca/ca_key.pem     a CA (keep ca_key.pem off the vehicles)\n"
    "  DIR/governance.p7s                the deployment's domain: authentication required,\n"
    "                                    discovery, liveliness, messages and every topic's\n"
    "                                    data encrypted, read and write access controlled\n"
    "  DIR/identities/NAME/              cert.pem, key.pem, permissions.p7s for each host\n"
    "                                    of the deployment and for the tools (operator)\n"
    "Copy to each host only its own identity, ca.pem and governance.p7s.\n"
    "  --dir DIR      where to write (default: the deployment's security.dir)\n"
    "  --days N       validity of certificates and permissions (default 3650)\n"
    "  --force        make a new CA and new keys for every identity (else an existing CA\n"
    "                 and identities are kept and only the signed documents are renewed)\n"
    "  --identity N   also make identity N (repeatable), e.g. a second tools' laptop\n";

int usage_error(const std::string& message) {
  std::cerr << "flisp security: " << message << "\n\n" << kUsage;
  return kExitUsage;
}

}  // namespace

int security_command(const Args& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::cout << kUsage;
    return args.empty() ? kExitUsage : kExitOk;
  }
  if (args[0] != "init") return usage_error("unknown subcommand '" + args[0] + "'");
  if (args.size() < 2) return usage_error("init needs a DEPLOYMENT file");
  core::security::SecurityInitOptions options;
  std::vector<std::string> extra_identities;
  for (std::size_t i = 2; i < args.size(); ++i) {
    const std::string& arg = args[i];
    const bool has_value = i + 1 < args.size();
    if (arg == "--force") {
      options.force = true;
    } else if ((arg == "--dir" || arg == "--days" || arg == "--identity") && !has_value) {
      return usage_error(arg + " needs a value");
    } else if (arg == "--dir") {
      options.dir = args[++i];
    } else if (arg == "--identity") {
      extra_identities.push_back(args[++i]);
    } else if (arg == "--days") {
      uint64_t days = 0;
      if (!parse_number(args[++i], 36500, days) || days == 0) {
        return usage_error("--days '" + args[i] + "' must be an integer 1..36500");
      }
      options.days = static_cast<int>(days);
    } else {
      return usage_error("unknown option '" + arg + "'");
    }
  }
  try {
    const core::Deployment deployment = core::load_deployment(args[1]);
    if (options.dir.empty()) options.dir = deployment.transport.security.dir;
    if (options.dir.empty()) {
      return usage_error("the deployment has no security.dir: give --dir");
    }
    options.name = deployment.name;
    options.domain_id = deployment.domain_id;
    std::set<std::string> seen;
    const auto add = [&](const std::string& identity) {
      if (seen.insert(identity).second) options.identities.push_back(identity);
    };
    for (const core::HostSpec& host : deployment.hosts) add(host.name);
    add(core::security::kToolIdentity);
    for (const std::string& identity : extra_identities) add(identity);
    std::cout << "flisp security: files for deployment '" << deployment.name << "' in "
              << options.dir << "\n";
    core::security::init_security(options, std::cout);
    return kExitOk;
  } catch (const std::exception& error) {  // a bad deployment file, an openssl failure
    std::cerr << "flisp security: " << error.what() << "\n";
  }
  return kExitFailure;
}

}  // namespace flisp::apps
