#include "common/farm/zap_handler.h"

#include <zmq.h>

#include <array>
#include <cstring>
#include <vector>

#include "common/farm/zmq_native.h"

namespace sda {

struct ZapHandler::Impl {
  zmq::socket_t socket;
  std::array<std::uint8_t, 32> client{};
};

ZapHandler::ZapHandler(ZmqContext& context, std::string client_public_z85)
    : impl_(std::make_unique<Impl>(Impl{zmq::socket_t(native(context), zmq::socket_type::rep), {}})) {
  if (!zmq_z85_decode(impl_->client.data(), client_public_z85.c_str()))
    throw std::runtime_error("ZAP: the farm's client key is not Z85");
  impl_->socket.set(zmq::sockopt::linger, 0);
  impl_->socket.bind("inproc://zeromq.zap.01");
  thread_ = std::thread([this] {
    // The thread's edge: a malformed request is answered with a refusal, never thrown.
    while (!stop_) {
      zmq::pollitem_t item{impl_->socket.handle(), 0, ZMQ_POLLIN, 0};
      try {
        if (zmq::poll(&item, 1, std::chrono::milliseconds(50)) <= 0) continue;
        std::vector<zmq::message_t> request;
        if (!zmq::recv_multipart(impl_->socket, std::back_inserter(request))) continue;
        // version, request id, domain, address, identity, mechanism, credentials...
        const bool ok = request.size() >= 7 && request[0].to_string() == "1.0" && request[5].to_string() == "CURVE" &&
                        request[6].size() == 32 && std::memcmp(request[6].data(), impl_->client.data(), 32) == 0;
        ++(ok ? accepted_ : refused_);
        const std::string id = request.size() > 1 ? request[1].to_string() : "";
        const std::array<zmq::const_buffer, 6> reply{zmq::str_buffer("1.0"),
                                                     zmq::buffer(id),
                                                     zmq::buffer(std::string_view(ok ? "200" : "400")),
                                                     zmq::buffer(std::string_view(ok ? "OK" : "not this farm's key")),
                                                     zmq::str_buffer(""),
                                                     zmq::str_buffer("")};
        zmq::send_multipart(impl_->socket, reply);
      } catch (const zmq::error_t&) {
        // the context is going away
      }
    }
  });
}

ZapHandler::~ZapHandler() {
  stop_ = true;
  thread_.join();
}

}  // namespace sda
