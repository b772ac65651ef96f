// Job and Outcome to and from their LCM types (lcmtypes/), with validation: a message from the
// network is untrusted input, so a malformed one raises WireError naming the problem.
// Only farm code includes this; the rest of the program never sees generated types.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/farm/scene_bundle.h"
#include "common/farm/wire_header.h"
#include "common/farm/wire_schema.h"
#include "common/search/job.h"
#include "sda/job_t.hpp"
#include "sda/outcome_t.hpp"
#include "sda/scene_blob_t.hpp"
#include "sda/work_request_t.hpp"

namespace sda {

class WireError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::int64_t now_utime();

pose_t to_wire(const Pose& pose);
// The pose, or nullopt when it is not finite or not a rotation (the caller names it: no message
// is built for the many poses that decode).
std::optional<Pose> from_wire(const pose_t& pose);
configuration_t to_wire(const Configuration& configuration);
// `what` names the message in errors.
Configuration from_wire(const configuration_t& message, const char* what);
// Throws WireError naming `what` unless `active` is one of the configuration's objects.
void require_active_in(const Configuration& configuration, int active, const std::string& what);
job_t to_wire(const Job& job, const WireHeader& header, const std::string& scene_hash);
Job from_wire(const job_t& message);
outcome_t to_wire(const Outcome& outcome, const WireHeader& header, const std::string& worker_id);
Outcome from_wire(const outcome_t& message);
scene_blob_t to_wire(const SceneBundle& bundle, const WireHeader& header);
SceneBundle from_wire(const scene_blob_t& message);

// LCM encoding of any generated type into bytes, and back. decode() throws WireError when the
// bytes are not exactly one well-formed message of that type.
template <class Message>
std::vector<std::uint8_t> encode(const Message& message) {
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(message.getEncodedSize()));
  if (message.encode(bytes.data(), 0, static_cast<int>(bytes.size())) != static_cast<int>(bytes.size()))
    throw WireError("could not encode a message");
  return bytes;
}

// The generated decoders trust every length and count: wire_schema::check() bounds them first.
// What they still throw becomes WireError too, which every receiver counts and drops.
template <class Message>
Message decode(const void* data, std::size_t size, const char* what) {
  const auto malformed = [&](const std::string& why) {
    return WireError(std::string("malformed ") + what + " message (" + std::to_string(size) + " bytes): " + why);
  };
  static const wire_schema::Layout* const layout = wire_schema::layout(Message::getTypeName());  // once per type
  if (!layout) throw malformed(std::string("no wire layout for ") + Message::getTypeName());
  if (size > 0x7fffffff) throw malformed("larger than 2 GiB");
  if (std::string error = wire_schema::check(*layout, static_cast<const std::uint8_t*>(data), size); !error.empty())
    throw malformed(error);
  Message message;
  int decoded = -1;
  try {
    decoded = message.decode(data, 0, static_cast<int>(size));
  } catch (const std::exception& e) {
    throw malformed(e.what());
  }
  if (decoded != static_cast<int>(size))
    throw malformed(decoded < 0 ? "not a " + std::string(Message::getTypeName()) : "trailing bytes");
  return message;
}

}  // namespace sda
