// The coordinator's gatekeeper on the work plane: ZeroMQ asks it (ZAP, RFC 27) about every
// CURVE handshake, and it lets in only clients holding the farm key's client key. Runs a thread
// of its own for its lifetime; one per process context, before the socket it guards binds.
#pragma once

#include <atomic>
#include <memory>
#include <string>
#include <thread>

#include "common/farm/zmq_context.h"

namespace sda {

class ZapHandler {
 public:
  ZapHandler(ZmqContext& context, std::string client_public_z85);
  ~ZapHandler();
  ZapHandler(const ZapHandler&) = delete;
  ZapHandler& operator=(const ZapHandler&) = delete;

  long accepted() const { return accepted_; }
  long refused() const { return refused_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::atomic<bool> stop_{false};
  std::atomic<long> accepted_{0}, refused_{0};
  std::thread thread_;
};

}  // namespace sda
