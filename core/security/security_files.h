// Where the DDS Security files of a deployment live (docs/security.md), shared
// by `flisp security init`, which makes them, and the runtime, which loads them:
//   DIR/ca.pem                        identity and permissions CA certificate
//   DIR/governance.p7s                domain rules, signed by the CA
//   DIR/identities/NAME/cert.pem      NAME's certificate, signed by the CA
//   DIR/identities/NAME/key.pem       NAME's private key
//   DIR/identities/NAME/permissions.p7s  what NAME may publish and subscribe, signed
//   DIR/ca/ca_key.pem                 the CA's private key: keep it off the vehicles
// NAME is a host of the deployment (its processes use it) or the tools' identity.
#pragma once

#include <string>

namespace flisp::core::security {

/// The identity `flisp topic`, `record` and `replay` use unless told otherwise.
constexpr const char* kToolIdentity = "operator";

struct SecurityFiles {
  std::string ca_certificate;
  std::string governance;
  std::string certificate;
  std::string private_key;
  std::string permissions;
  std::string ca_private_key;
};

SecurityFiles security_files(const std::string& dir, const std::string& identity);

/// "" when every file an identity needs exists, else which one is missing, e.g.
/// "security: identity 'gcs' has no certificate (/s/identities/gcs/cert.pem); run
/// `flisp security init`".
std::string missing_security_file(const SecurityFiles& files, const std::string& identity);

}  // namespace flisp::core::security
