#pragma once
// The run inlined in an HTML report (lost::report::report_page), parsed.
#include <gtest/gtest.h>

#include <string>

#include <nlohmann/json.hpp>

namespace lost::test {

inline nlohmann::json report_data(const std::string& page) {
  const std::string slot = "const LOST_REPORT = ";
  const auto at = page.find(slot);
  if (at == std::string::npos) {
    ADD_FAILURE() << "the page holds no report data";
    return nullptr;
  }
  const auto start = at + slot.size();
  return nlohmann::json::parse(page.substr(start, page.find(";</script>", start) - start));
}

}  // namespace lost::test
