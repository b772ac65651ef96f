// ZeroMQ behind sda::ZmqContext, and the framing of work-plane messages: [type][LCM bytes] from
// a DEALER, with the sender's identity in front at the ROUTER. Include only from .cc files.
#pragma once

#include <string>
#include <vector>
#include <zmq.hpp>
#include <zmq_addon.hpp>

#include "common/farm/zmq_context.h"

namespace sda {

struct ZmqContext::Impl {
  zmq::context_t context;
};

inline zmq::context_t& native(ZmqContext& c) { return c.impl().context; }

// Message types on the work plane.
inline constexpr const char* kWorkRequest = "request";
inline constexpr const char* kJob = "job";
inline constexpr const char* kOutcome = "outcome";
inline constexpr const char* kSceneBlob = "scene";

}  // namespace sda
