#include "core/security/security_files.h"

#include <filesystem>
#include <utility>
#include <vector>

namespace flisp::core::security {

SecurityFiles security_files(const std::string& dir, const std::string& identity) {
  const std::filesystem::path root(dir);
  const std::filesystem::path own = root / "identities" / identity;
  return {(root / "ca.pem").string(),         (root / "governance.p7s").string(),
          (own / "cert.pem").string(),        (own / "key.pem").string(),
          (own / "permissions.p7s").string(), (root / "ca" / "ca_key.pem").string()};
}

std::string missing_security_file(const SecurityFiles& files, const std::string& identity) {
  const std::vector<std::pair<const char*, const std::string*>> needed{
      {"CA certificate", &files.ca_certificate},
      {"governance", &files.governance},
      {"certificate", &files.certificate},
      {"private key", &files.private_key},
      {"permissions", &files.permissions}};
  for (const auto& [what, path] : needed) {
    std::error_code error;
    if (!std::filesystem::is_regular_file(*path, error)) {
      return "security: identity '" + identity + "' has no " + what + " (" + *path +
             "); run `flisp security init`";
    }
  }
  return "";
}

}  // namespace flisp::core::security
