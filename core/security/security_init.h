// `flisp security init`: a CA, and for each identity a prime256v1 key, a
// certificate signed by the CA and signed permissions; one signed governance for
// the domain. The openssl command does the cryptography (OpenSSL 3, as Fast DDS's
// security plugins); the XML follows the OMG DDS Security 1.1 schemas in the
// element order Fast DDS 2.9's parsers expect. Plain C++, no DDS.
#pragma once

#include <cstdint>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace flisp::core::security {

struct SecurityInitOptions {
  std::string dir;                      ///< where the files go (security_files.h)
  std::string name;                     ///< the deployment's, in the CA's subject
  uint32_t domain_id = 0;               ///< the one domain the governance and grants cover
  std::vector<std::string> identities;  ///< hosts, and the tools' identity
  int days = 3650;                      ///< validity of the certificates and grants
  bool force = false;                   ///< replace an existing CA (new keys for all)
};

struct SecurityInitError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Makes every file, printing one line per identity on `log`. An existing CA is
/// kept (new identities are signed by it) unless `force`; an identity whose
/// certificate exists is kept. Throws SecurityInitError naming the step and
/// openssl's message when a command fails, or when openssl is not installed.
void init_security(const SecurityInitOptions& options, std::ostream& log);

/// The governance document for `domain_id`: join access control, discovery,
/// liveliness and RTPS messages encrypted, every topic with read and write
/// access control and encrypted data and metadata.
std::string governance_xml(uint32_t domain_id);

/// The permissions of one identity: `subject` in RFC 2253 order as
/// `openssl x509 -subject -nameopt RFC2253` prints it (Fast DDS matches it
/// exactly), valid from `not_before` to `not_after` (YYYY-MM-DDThh:mm:ss UTC),
/// publish and subscribe on every topic of `domain_id`, everything else denied.
std::string permissions_xml(const std::string& identity, const std::string& subject,
                            uint32_t domain_id, const std::string& not_before,
                            const std::string& not_after);

}  // namespace flisp::core::security
