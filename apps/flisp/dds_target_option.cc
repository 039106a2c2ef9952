#include "apps/flisp/dds_target_option.h"

#include <cstdlib>
#include <stdexcept>

#include "apps/flisp/number_option.h"

namespace flisp::apps {

uint32_t parse_domain(const std::string& text) {
  uint64_t value = 0;
  if (!parse_number(text, 232, value)) {
    throw std::invalid_argument("domain id '" + text + "' must be an integer 0..232");
  }
  return static_cast<uint32_t>(value);
}

uint32_t default_domain_id() {
  const char* env = std::getenv("FLISP_DOMAIN_ID");
  return env == nullptr ? 0 : parse_domain(env);
}

bool parse_dds_target_option(const std::string& flag, const std::function<const std::string&()>& value,
                             uint32_t& domain_id, core::TransportSpec& transport) {
  if (flag == "--deployment") {
    const core::Deployment deployment = core::load_deployment(value());
    domain_id = deployment.domain_id;
    const std::string identity = transport.security.identity;  // an --identity given before
    transport = deployment.transport;
    transport.security.identity = identity;
    if (identity.empty()) {
      const char* env = std::getenv("FLISP_SECURITY_IDENTITY");
      if (env != nullptr) transport.security.identity = env;
    }
    return true;
  }
  if (flag == "--identity") {
    transport.security.identity = value();
    return true;
  }
  if (flag == "--domain") {
    domain_id = parse_domain(value());
    return true;
  }
  return false;
}

}  // namespace flisp::apps
