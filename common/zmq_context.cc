#include "common/zmq_context.h"

#include "common/zmq_native.h"

namespace sda {

ZmqContext::ZmqContext() : impl_(std::make_unique<Impl>()) {}
ZmqContext::~ZmqContext() = default;

}  // namespace sda
