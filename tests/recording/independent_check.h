// Test support: checks an MCAP file with the MCAP project's own readers
// (@mcap/core via tests/node/check_mcap.mjs) against what our reader gives
// (mcap_dump). Fails, not skips, when tests/node/node_modules is missing.
#pragma once

#include <string>

namespace flisp::recording::test {

/// REQUIREs that every message agrees and the CRCs check; returns the node
/// script's report line.
std::string check_with_mcap_core(const std::string& mcap_path);

}  // namespace flisp::recording::test
