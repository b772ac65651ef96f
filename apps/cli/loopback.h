// Whether a farm process can be reached and heard only from this host: what decides if a farm
// without a key warns. Decided by where it listens (a bind, the interface the kernel routes an
// LCM multicast group through), not by the TTL it sends with: a ttl=0 sender still receives
// what other hosts send to the group.
#pragma once

#include <string>

namespace sda::cli {

// inproc://, ipc://, memq://, and tcp:// to 127.x, localhost or [::1].
bool is_loopback(const std::string& endpoint);

// memq:// and file://; udpm:// when the kernel routes the group through the loopback device
// (`ip route add 224.0.0.0/4 dev lo`, as inside a test's namespace), not when a default route
// takes it to a network.
bool lcm_heard_only_here(const std::string& url);

}  // namespace sda::cli
