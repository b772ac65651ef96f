#include "common/farm/lcm_bus.h"

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace sda {

LcmBus::LcmBus(const std::string& url) : url_(url), lcm_(url) {
  if (url.empty()) throw std::runtime_error("an LCM URL is required (e.g. udpm://239.255.76.67:7667?ttl=0)");
  if (!lcm_.good())
    throw std::runtime_error("cannot open LCM at " + url +
                             " (for udpm:// the host needs a multicast route: ip route add 224.0.0.0/4 dev lo)");
  if (const char* drop = std::getenv("SDA_TEST_LCM_DROP"); drop && *drop) {
    char* end = nullptr;
    drop_rate_ = std::strtod(drop, &end);
    if (*end != '\0' || !(drop_rate_ >= 0 && drop_rate_ < 1))
      throw std::runtime_error(std::string("SDA_TEST_LCM_DROP must be a fraction in [0, 1), not '") + drop + "'");
    const char* seed = std::getenv("SDA_TEST_LCM_DROP_SEED");
    drop_random_ = SeededRandom(seed ? std::strtoull(seed, nullptr, 10) : 1);
  }
}

}  // namespace sda
