// Whether an endpoint or LCM URL stays on this host: what decides if a farm without a key warns.
#pragma once

#include <string>

namespace sda::cli {

// inproc://, ipc://, memq://, tcp:// to 127.x or localhost or [::1], and multicast with ttl=0.
inline bool is_loopback(const std::string& endpoint) {
  for (const char* local : {"inproc://", "ipc://", "memq://", "tcp://127.", "tcp://localhost:", "tcp://[::1]:"})
    if (endpoint.rfind(local, 0) == 0) return true;
  return endpoint.rfind("udpm://", 0) == 0 && endpoint.find("ttl=0") != std::string::npos;
}

}  // namespace sda::cli
