// DDS transport settings for tests: UDP only on 127.0.0.1 (tests use loopback only).
#pragma once

#include "core/deployment.h"

namespace flisp::test {

inline core::TransportSpec loopback_transport() {
  core::TransportSpec transport;
  transport.interfaces = {"127.0.0.1"};
  return transport;
}

}  // namespace flisp::test
