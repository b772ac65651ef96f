// The control plane's LCM URL for the farm programs: --lcm-url, else $LCM_DEFAULT_URL, else UDP
// multicast on this host's default group with the receive buffer docs/farm.md explains.
#pragma once

#include <cstdlib>
#include <string>

namespace sda::cli {

inline constexpr const char* kDefaultLcmUrl = "udpm://239.255.76.67:7667?ttl=0&recv_buf_size=4194304";

inline std::string lcm_url(const std::string& flag) {
  if (!flag.empty()) return flag;
  const char* env = std::getenv("LCM_DEFAULT_URL");
  return env && *env ? env : kDefaultLcmUrl;
}

}  // namespace sda::cli
