#include "common/farm/zmq_context.h"

#include "common/farm/zmq_native.h"

namespace sda {

ZmqContext::ZmqContext() : impl_(std::make_unique<Impl>()) {}
ZmqContext::~ZmqContext() = default;

}  // namespace sda
