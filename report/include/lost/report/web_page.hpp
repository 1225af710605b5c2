#pragma once
// The web console's one page (report/web/: HTML with its CSS and JS inlined
// at build time; no framework, nothing from the internet). lost-monitor
// --http serves it live; the same page with a run's data inlined is the HTML
// report of lost-monitor report --html and lost-sim's report.html.
#include <string>
#include <string_view>

namespace lost::report {

// Live: its script finds no report data and follows api/stream.
std::string_view console_page();

// A self-contained report: the page with `data_json` (the report's JSON:
// frames, trips, crumbs, poses, drift, window_s, about) inlined, shown with a
// time slider to replay the run.
std::string report_page(const std::string& data_json);

}  // namespace lost::report
