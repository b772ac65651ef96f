// The planning service's messages (sda serve) as the code above the wire reads them, and their
// publishing and subscribing on an LcmBus: a client's request on SDA_REQUEST, the service's
// reply on SDA_REPLY. Every field is checked on the way in (a request is untrusted input):
// what does not validate is counted by the bus as malformed, or, for a request that names
// itself, answered with an error naming the field (docs/service.md).
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/farm/scene_bundle.h"
#include "common/farm/wire_header.h"
#include "common/geometry/pose.h"
#include "common/search/plan_status.h"

namespace sda {

class LcmBus;

inline constexpr const char* kRequestChannel = "SDA_REQUEST";
inline constexpr const char* kReplyChannel = "SDA_REPLY";

// What one request may hold at most: far more than any pile the planner can search.
inline constexpr std::size_t kMaxRequestPoses = 1000;
inline constexpr std::size_t kMaxRequestName = 256;  // an object name, the ids, the policy
// How an error reply begins when the request named a scene by hash that the service does not
// hold (never sent, or sent so long ago that it went): the client sends it again.
inline constexpr const char* kUnknownScene = "unknown scene";

struct PlanRequest {
  WireHeader header;  // plan_id: the request id
  std::string client_id;
  std::string scene_hash;            // the scene's content hash (SceneBundle::hash)
  std::optional<SceneBundle> scene;  // the scene itself, or nullopt for one already sent
  // The perception: each named object's pose; the rest are gone. Empty: the scene file's poses.
  std::vector<std::pair<std::string, Pose>> perceived;
  bool settle = true;     // let the perceived poses come to rest first
  std::string policy;     // as --policy; "": sda
  double time_limit = 0;  // [s]; 0: the service's
  double gap = -1;        // < 0: the service's
  std::string engine;     // "": the service's --engine, else the scene's settled_with
};

struct PlanReply {
  enum class Status { planned, nothing_removable, error };
  struct Choice {
    std::string object;
    double predicted = NAN;  // NaN: not simulated
    std::string grasp;       // "": not simulated
  };
  struct Step {
    std::string object;
    double cost = NAN;  // NaN: not planned
  };
  struct Left {
    std::string object, status, message;
  };
  WireHeader header;  // plan_id: the request's id
  std::string client_id;
  Status status = Status::error;
  std::string error;  // with Status::error
  std::string scene_hash, engine, policy;
  std::vector<Choice> choices;            // the next removal first
  std::vector<Step> order;                // the whole order it would follow without perceiving again
  std::optional<PlanStatus> plan_status;  // sda's search
  double lower_bound = NAN;               // sda: infinity when no order is finite; NaN: not known
  double gap = NAN;                       // sda: infinity while no whole order is known
  std::vector<Left> left;
  std::int64_t simulations = 0, reused = 0;
  double planning_time = 0;  // [s]
};

std::string_view to_string(PlanReply::Status status);

void publish(LcmBus& bus, const PlanRequest& request);
void publish(LcmBus& bus, const PlanReply& reply);

// A request as it arrived: decoded, or why not with the ids it named (so that a client can be
// told), or nothing at all where the bytes are not a request (the bus counts those).
struct ArrivedRequest {
  std::optional<PlanRequest> request;
  std::string error;  // when `request` is empty: what is wrong, naming the field
  WireHeader header;  // as the message said, for the error reply
  std::string client_id;
};
void on_request(LcmBus& bus, std::function<void(const ArrivedRequest&)> handler);
// Replies that do not validate are counted by the bus and never reach `handler`.
void on_reply(LcmBus& bus, std::function<void(const PlanReply&)> handler);

// Bytes as a message's own (already opened, if sealed), decoded and checked as the handlers
// above get them: for a log or a fuzzer. Throw WireError when they are not one such message
// (decode_request: not a request at all; one that does not validate is an ArrivedRequest).
ArrivedRequest decode_request(const std::uint8_t* bytes, std::size_t size);
PlanReply decode_reply(const std::uint8_t* bytes, std::size_t size);
// The bytes publish() sends before any seal.
std::vector<std::uint8_t> encode_request(const PlanRequest& request);
std::vector<std::uint8_t> encode_reply(const PlanReply& reply);

}  // namespace sda
