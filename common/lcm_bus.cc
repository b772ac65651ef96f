#include "common/lcm_bus.h"

#include <stdexcept>

namespace sda {

LcmBus::LcmBus(const std::string& url) : url_(url), lcm_(url) {
  if (url.empty()) throw std::runtime_error("an LCM URL is required (e.g. udpm://239.255.76.67:7667?ttl=0)");
  if (!lcm_.good())
    throw std::runtime_error("cannot open LCM at " + url +
                             " (for udpm:// the host needs a multicast route: ip route add 224.0.0.0/4 dev lo)");
}

}  // namespace sda
