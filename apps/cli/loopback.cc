#include "apps/cli/loopback.h"

#include <arpa/inet.h>
#include <ifaddrs.h>
#include <net/if.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdint>

namespace sda::cli {

bool is_loopback(const std::string& endpoint) {
  for (const char* local : {"inproc://", "ipc://", "memq://", "tcp://127.", "tcp://localhost:", "tcp://[::1]:"})
    if (endpoint.rfind(local, 0) == 0) return true;
  return false;
}

namespace {

// Whether any interface but loopback is up: with none, nothing can be heard from elsewhere.
bool only_loopback_up() {
  ifaddrs* list = nullptr;
  if (getifaddrs(&list) != 0) return false;
  bool only = true;
  for (ifaddrs* a = list; a; a = a->ifa_next)
    if ((a->ifa_flags & IFF_UP) && !(a->ifa_flags & IFF_LOOPBACK)) only = false;
  freeifaddrs(list);
  return only;
}

// The source address the kernel picks for datagrams to `group` tells the route: a loopback one,
// or none (0.0.0.0: lo's 127.0.0.1 is host-scoped) on a host with no other interface up, when
// the route goes through the loopback device, which is also where the group is joined.
bool routed_through_loopback(const std::string& group) {
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(7667);
  if (inet_pton(AF_INET, group.c_str(), &to.sin_addr) != 1) return false;
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return false;
  sockaddr_in from{};
  socklen_t length = sizeof from;
  const bool routed = connect(fd, reinterpret_cast<const sockaddr*>(&to), sizeof to) == 0 &&
                      getsockname(fd, reinterpret_cast<sockaddr*>(&from), &length) == 0;
  close(fd);
  if (!routed) return false;
  const std::uint32_t source = ntohl(from.sin_addr.s_addr);
  return (source >> 24) == 127 || (source == 0 && only_loopback_up());
}

}  // namespace

bool lcm_heard_only_here(const std::string& url) {
  if (url.rfind("memq://", 0) == 0 || url.rfind("file://", 0) == 0) return true;
  const std::string udpm = "udpm://";
  if (url.rfind(udpm, 0) != 0) return false;  // tcpq:// and the rest reach a server somewhere
  std::string group = url.substr(udpm.size());
  group = group.substr(0, group.find_first_of(":?"));
  return routed_through_loopback(group.empty() ? "239.255.76.67" : group);  // LCM's default group
}

}  // namespace sda::cli
