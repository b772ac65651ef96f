// The fields every farm message carries, on either plane, and their copy into a generated
// message (any type with these four fields).
#pragma once

#include <cstdint>
#include <string>

namespace sda {

struct WireHeader {
  std::string farm_id;     // receivers ignore other farms
  std::string plan_id;     // "" while a process is idle
  std::int64_t seq = 0;    // per sender, from 0
  std::int64_t utime = 0;  // the sender's clock when sent [µs since the Unix epoch]
};

template <class Message>
void stamp(Message& m, const WireHeader& h) {
  m.utime = h.utime;
  m.farm_id = h.farm_id;
  m.plan_id = h.plan_id;
  m.seq = h.seq;
}

template <class Message>
WireHeader header_of(const Message& m) {
  return {m.farm_id, m.plan_id, m.seq, m.utime};
}

}  // namespace sda
