// Which DDS domain and transport a tool joins, read the same way by `flisp
// topic`, `record` and `replay`: --deployment FILE (its domain and transport)
// or --domain N (0..232), by default $FLISP_DOMAIN_ID, else 0; in a deployment
// with DDS Security, --identity NAME (default $FLISP_SECURITY_IDENTITY, else
// "operator") says whose certificate the tool presents.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "core/deployment.h"

namespace flisp::apps {

/// `text` as a DDS domain id; throws std::invalid_argument for anything but 0..232.
uint32_t parse_domain(const std::string& text);

/// $FLISP_DOMAIN_ID as a domain id when set, else 0.
uint32_t default_domain_id();

/// When `flag` is --deployment, --domain or --identity, reads its value with
/// `value()` and sets `domain_id` (and `transport`, from the deployment) or the
/// security identity; false, with nothing read, for any other flag.
bool parse_dds_target_option(const std::string& flag, const std::function<const std::string&()>& value,
                             uint32_t& domain_id, core::TransportSpec& transport);

}  // namespace flisp::apps
