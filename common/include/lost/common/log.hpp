#pragma once
// The one log format of every LOST process. On a terminal: time, process,
// level, message. Under systemd (JOURNAL_STREAM set): journald adds the time,
// so lines carry a <N> syslog priority prefix that journald turns into the
// entry's priority, then process, level and message.
#include <optional>
#include <string>
#include <string_view>

#include <spdlog/spdlog.h>

namespace lost::common {

// Sets the default spdlog logger for this process, writing to stderr.
void setup_logging(const std::string& process, spdlog::level::level_enum level = spdlog::level::info);

// "trace", "debug", "info", "warn", "error", "critical", "off".
std::optional<spdlog::level::level_enum> parse_log_level(std::string_view name);

}  // namespace lost::common
