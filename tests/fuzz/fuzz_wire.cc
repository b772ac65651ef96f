// Every wire decoder on any bytes: the first byte picks the type, the rest is the message. Only
// WireError may come out; anything else (a crash, another exception) is a finding.
#include "common/farm/service_plane.h"
#include "common/farm/wire.h"
#include "sda/bound_t.hpp"
#include "sda/cache_entry_t.hpp"
#include "sda/heartbeat_t.hpp"
#include "sda/plan_summary_t.hpp"
#include "sda/progress_t.hpp"
#include "tests/fuzz/fuzz_harness.h"

namespace {

template <class Message>
void decode_only(const std::uint8_t* data, std::size_t size) {
  sda::decode<Message>(data, size, Message::getTypeName());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint8_t* body = data + 1;
  const std::size_t n = size - 1;
  try {
    switch (data[0] % 11) {
      case 0:
        sda::from_wire(sda::decode<sda::job_t>(body, n, "job"));
        break;
      case 1:
        sda::from_wire(sda::decode<sda::outcome_t>(body, n, "outcome"));
        break;
      case 2:
        sda::from_wire(sda::decode<sda::scene_blob_t>(body, n, "scene blob"));
        break;
      case 3:
        decode_only<sda::work_request_t>(body, n);
        break;
      case 4:
        decode_only<sda::heartbeat_t>(body, n);
        break;
      case 5:
        decode_only<sda::bound_t>(body, n);
        break;
      case 6: {
        const auto entry = sda::decode<sda::cache_entry_t>(body, n, "cache entry");
        sda::from_wire(entry.configuration, "cache entry");
        sda::from_wire(entry.outcome);
        break;
      }
      case 7:
        decode_only<sda::plan_summary_t>(body, n);
        break;
      case 8:
        decode_only<sda::progress_t>(body, n);
        break;
      case 9:
        sda::decode_request(body, n);
        break;
      case 10:
        sda::decode_reply(body, n);
        break;
    }
  } catch (const sda::WireError&) {
  }
  return 0;
}
