#include "lost/report/web_page.hpp"

#include <stdexcept>

namespace lost::report {

std::string report_page(const std::string& data_json) {
  static constexpr std::string_view kSlot = "/*LOST:DATA*/null";
  std::string page(console_page());
  const auto at = page.find(kSlot);
  if (at == std::string::npos) throw std::logic_error("the web page has no data slot");
  // Inside <script>, "</" could close the element: JSON may write it as "<\/".
  std::string data;
  data.reserve(data_json.size());
  for (std::size_t i = 0; i < data_json.size(); ++i) {
    data += data_json[i];
    if (data_json[i] == '<' && i + 1 < data_json.size() && data_json[i + 1] == '/') data += '\\';
  }
  page.replace(at, kSlot.size(), data);
  return page;
}

}  // namespace lost::report
