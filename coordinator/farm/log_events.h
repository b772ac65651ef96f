// The messages of an lcm-logger log, read once for every use of a log: the replay of a plan and
// a coordinator's warm start. A keyed farm's log is read with its key.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/farm/farm_key.h"

namespace sda {

struct LoggedMessage {
  std::string channel;
  std::int64_t time;               // the logger's clock [µs]
  std::vector<std::uint8_t> data;  // the message, its tag taken off
};

// LCM writes its own self-test messages into every log.
inline constexpr const char* kLcmSelfTestChannel = "LCM_SELF_TEST";

// Every message of the log but LCM's self-test; with a farm key, only those with its tag and,
// per sender, a counter above the last one read (the others are counted in `unauthenticated`). Throws
// std::runtime_error when the file is not a readable LCM log.
std::vector<LoggedMessage> read_log(const std::string& log_file, const FarmKey* key, std::int64_t& unauthenticated);

}  // namespace sda
