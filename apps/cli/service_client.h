// A client of `sda serve` (apps/cli/plan_service.h) on the LCM bus: what `sda request`,
// `sda execute --service` and Python's sdafarm.Client use. It sends a scene's files once and
// names it by hash after that, sending it again should the service have let it go.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "common/farm/farm_key.h"
#include "common/farm/service_plane.h"
#include "coordinator/policy/policy.h"

namespace sda {
class LcmBus;
}

namespace sda::cli {

class ServiceClient {
 public:
  // Throws std::runtime_error when the URL cannot be opened.
  ServiceClient(const std::string& lcm_url, const std::optional<FarmKey>& key, const std::string& farm_id);
  ~ServiceClient();
  ServiceClient(const ServiceClient&) = delete;
  ServiceClient& operator=(const ServiceClient&) = delete;

  // Sends `request` (its ids, farm and scene filled in here: `scene` the bundle of the scene it
  // is about) and waits up to `timeout` seconds for the reply. Throws std::runtime_error when
  // none comes in time, naming the channel and the farm.
  PlanReply ask(PlanRequest request, const SceneBundle& scene, double timeout);

  const std::string& client_id() const { return client_id_; }

 private:
  std::optional<PlanReply> wait_for(const std::string& request_id, double timeout);

  std::unique_ptr<LcmBus> bus_;
  std::string farm_id_, client_id_;
  std::int64_t seq_ = 0;
  std::vector<std::string> sent_;  // scene hashes sent
  std::optional<PlanReply> arrived_;
  std::string awaited_;
};

// What `execute --service` asks the service for, beside each perception.
struct ServiceAsk {
  std::string policy;     // as --policy
  double time_limit = 0;  // [s]; 0: the service's
  double gap = -1;        // < 0: the service's
  std::string engine;     // "": the scene's
  double timeout = 60;    // [s] beyond the time limit, for the reply
};

// A policy whose decisions are the service's: each perception is sent as it is (at rest: the
// closed loop settles it), the reply read back into a Decision. Throws std::runtime_error from
// decide() for an error reply or one that names objects the scene lacks.
std::unique_ptr<Policy> service_policy(ServiceClient& client, const Scene& scene, SceneBundle bundle, ServiceAsk ask,
                                       PolicyKind kind);

// The reply as JSON (docs/schemas/service-reply.schema.json), whose "reply" key says this version.
inline constexpr int kServiceReplyVersion = 1;
std::string reply_json(const PlanReply& reply);
}  // namespace sda::cli
