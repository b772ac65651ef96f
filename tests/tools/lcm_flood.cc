// lcm_flood URL CHANNEL BYTES SECONDS [PER_SECOND]: what an attacker on the farm's group sends,
// for the hardening test (tests/apps/farm_hardening_test.sh): messages of BYTES random-looking
// bytes on CHANNEL for SECONDS, paced to PER_SECOND (default: as fast as it can). Bounded in
// time by construction; the URL must be given (a test's own namespace).
#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

int main(int argc, char** argv) {
  if (argc < 5) {
    std::cerr << "usage: lcm_flood URL CHANNEL BYTES SECONDS [PER_SECOND]\n";
    return 2;
  }
  const std::string url = argv[1], channel = argv[2];
  const long bytes = std::atol(argv[3]);
  const double seconds = std::atof(argv[4]), rate = argc > 5 ? std::atof(argv[5]) : 0;
  if (bytes < 1 || bytes > (1 << 20) || !(seconds > 0 && seconds <= 600) || rate < 0) {
    std::cerr << "lcm_flood: BYTES in [1, 1 MiB], SECONDS in (0, 600], PER_SECOND ≥ 0\n";
    return 2;
  }
  lcm::LCM lcm(url);
  if (!lcm.good()) {
    std::cerr << "lcm_flood: cannot open " << url << "\n";
    return 2;
  }
  std::vector<std::uint8_t> message(static_cast<std::size_t>(bytes));
  std::uint32_t x = 2463534242u;  // xorshift: the same garbage every run
  const auto start = std::chrono::steady_clock::now();
  long sent = 0;
  for (;;) {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (elapsed >= seconds) break;
    if (rate > 0 && sent >= rate * elapsed) {
      std::this_thread::sleep_for(std::chrono::microseconds(200));
      continue;
    }
    for (auto& b : message) {
      x ^= x << 13;
      x ^= x >> 17;
      x ^= x << 5;
      b = static_cast<std::uint8_t>(x);
    }
    lcm.publish(channel, message.data(), static_cast<unsigned>(message.size()));
    ++sent;
  }
  std::cout << "lcm_flood: " << sent << " messages of " << bytes << " bytes on " << channel << " in " << seconds
            << " s\n";
  return 0;
}
