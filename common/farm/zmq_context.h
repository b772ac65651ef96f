// The process's ZeroMQ context, shared by every socket (inproc:// endpoints need one context).
// ZeroMQ's own types stay in common/farm/zmq_native.h, for the few .cc files that use sockets.
#pragma once

#include <memory>

namespace sda {

class ZmqContext {
 public:
  ZmqContext();
  ~ZmqContext();
  ZmqContext(const ZmqContext&) = delete;
  ZmqContext& operator=(const ZmqContext&) = delete;

  struct Impl;
  Impl& impl() { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace sda
