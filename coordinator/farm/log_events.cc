#include "coordinator/farm/log_events.h"

#include <lcm/lcm-cpp.hpp>

#include <optional>
#include <stdexcept>

#include "common/farm/message_seal.h"

namespace sda {

std::vector<LoggedMessage> read_log(const std::string& log_file, const FarmKey* key, std::int64_t& unauthenticated) {
  lcm::LogFile log(log_file, "r");
  if (!log.good()) throw std::runtime_error(log_file + ": cannot be read as an LCM log");
  // A log's messages are old by design: the tag and each sender's counters are checked, not the clock.
  std::optional<MessageSeal> seal = key ? std::optional<MessageSeal>(std::in_place, *key) : std::nullopt;
  std::vector<LoggedMessage> messages;
  while (const lcm::LogEvent* e = log.readNextEvent()) {
    if (e->channel == kLcmSelfTestChannel) continue;  // LCM's own, in every log: not the farm's, nor an intruder's
    const auto* bytes = static_cast<const std::uint8_t*>(e->data);
    long size = e->datalen;
    SealRefusal why;
    if (seal) size = seal->open_logged(e->channel, bytes, static_cast<std::size_t>(size), why);
    if (size < 0) {
      ++unauthenticated;
      continue;
    }
    messages.push_back({e->channel, e->timestamp, std::vector<std::uint8_t>(bytes, bytes + size)});
  }
  return messages;
}

}  // namespace sda
