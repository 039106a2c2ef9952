// The monitor's page (components/monitor_web/web/), embedded into the program
// at build time by embed_web_assets.cmake.
#pragma once

#include <string>
#include <vector>

namespace flisp::monitor_web {

struct WebAsset {
  std::string path;          ///< URL path, e.g. "/" or "/monitor.js"
  std::string content_type;
  std::string body;
};

std::vector<WebAsset> web_assets();

}  // namespace flisp::monitor_web
