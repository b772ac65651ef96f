// sda farm status: what a running farm is doing, from its control plane (docs/farm.md#watching-a-farm).
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <boost/program_options.hpp>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>

#include "apps/cli/farm_key_flag.h"
#include "apps/cli/lcm_url.h"
#include "apps/cli/run_guarded.h"
#include "apps/cli/scene_arguments.h"
#include "apps/cli/usage_error.h"
#include "apps/sda/commands.h"
#include "common/farm/control_plane.h"
#include "common/farm/farm_key.h"
#include "common/farm/lcm_bus.h"
#include "coordinator/farm/farm_watch.h"

namespace po = boost::program_options;

namespace sda::cli {
namespace {

std::atomic<bool> interrupted{false};
void on_interrupt(int) { interrupted = true; }

// " (68 messages refused: 68 sent more than a minute from now)", or "" when none was.
std::string refusals(const LcmBus& bus) {
  if (bus.unauthenticated() == 0) return "";
  return " (" + std::to_string(bus.unauthenticated()) + " messages refused: " + bus.refusals_text() + ")";
}

double seconds_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

int farm_status_command(const std::vector<std::string>& args) {
  std::string url, farm_id = "sda";
  double seconds = 3;
  std::optional<std::string> key_file;  // --farm-key, when given
  po::options_description options("sda farm status — the coordinators, workers and channels of a running farm");
  options.add_options()("help,h", "print this help")("lcm-url", po::value(&url),
                                                     "control plane (default: $LCM_DEFAULT_URL, else udpm multicast)")(
      "farm-id", po::value(&farm_id)->default_value(farm_id), "the farm to show; \"\" shows every farm")(
      "seconds", po::value(&seconds), "listen this long (default: 3; on a terminal, refresh until Ctrl-C)")(
      "json", "print one JSON object instead of the table")(
      "farm-key", farm_key_value(key_file), "the farm's key, for an authenticated farm (default: $SDA_FARM_KEY)")(
      "from-log",
      "the bus carries a log played back (lcm-logplayer): a keyed farm's messages are checked by their "
      "tag and each sender's counter order, not the clock, since a log is old by design");
  po::variables_map vm;
  try {
    vm = parse_arguments(args, options, "");
  } catch (const po::error& e) {
    std::cerr << "sda farm status: " << e.what() << "\n" << options;
    return kExitError;
  }
  if (vm.count("help")) {
    std::cout << options << "\nExit codes: 0 something was heard, 1 nothing on the control plane, 2 error.\n";
    return kExitOk;
  }
  if (!(seconds > 0) || seconds > 86400) {
    std::cerr << "sda farm status: --seconds must be in (0, 86400]\n";
    return kExitError;
  }
  return run_guarded("sda farm status", [&] {
    LcmBus bus(lcm_url(url));
    const std::optional<FarmKey> key = farm_key_from(key_file);
    if (key) bus.authenticate_with(*key, vm.count("from-log") > 0);
    const double start = seconds_now();
    FarmWatch watch(farm_id, start);
    on_heartbeat(bus, [&](const Heartbeat& m) { watch.heard(m, seconds_now()); });
    on_progress(bus, [&](const Progress& m) { watch.heard(m, seconds_now()); });
    on_plan_summary(bus, [&](const PlanSummary& m) { watch.heard(m, seconds_now()); });
    bus.count_every_channel([&](const std::string& channel, std::size_t bytes) { watch.counted(channel, bytes); });
    // On a terminal, the table refreshes in place every second until Ctrl-C (or --seconds).
    const bool live = isatty(STDOUT_FILENO) && !vm.count("json");
    const double until = start + (live && !vm.count("seconds") ? 86400 : seconds);
    std::signal(SIGINT, on_interrupt);
    std::signal(SIGTERM, on_interrupt);
    // Said once subscribed, so that a script can start a player (or a farm) after it, not a guess later.
    std::cerr << "sda farm status: listening on " << bus.url() << " for "
              << (until - start >= 86400 ? std::string("as long as it runs") : std::to_string(until - start) + " s")
              << "\n";
    double next_draw = start + 1;
    while (!interrupted && seconds_now() < until) {
      bus.handle(static_cast<int>(std::clamp((std::min(until, next_draw) - seconds_now()) * 1000, 1.0, 100.0)));
      if (live && seconds_now() >= next_draw) {
        std::cout << "\033[H\033[2J" << watch.text(seconds_now()) << "\n(Ctrl-C to stop)\n" << std::flush;
        next_draw += 1;
      }
    }
    const double now = seconds_now();
    if (watch.empty()) {
      char took[32];
      std::snprintf(took, sizeof took, "%.1f", now - start);
      std::cerr << "sda farm status: nothing heard from farm '" << farm_id << "' on " << bus.url() << " in " << took
                << " s" << refusals(bus) << "\n";
      if (key && !vm.count("from-log") && bus.refused(SealRefusal::stale) > 0)
        std::cerr << "sda farm status: messages older than a minute are refused live; if this is a log played "
                     "back, give --from-log\n";
      // Without a key, a keyed farm's messages do not decode: their tag follows the message.
      bool farm_channels = false;
      for (const auto& [channel, counted] : watch.channels()) farm_channels |= channel.rfind("SDA_", 0) == 0;
      if (!key && farm_channels && bus.malformed() > 0)
        std::cerr << "sda farm status: a keyed farm is talking on this bus (" << bus.malformed()
                  << " of its messages did not decode without the key): give --farm-key FILE\n";
      if (!watch.channels().empty()) std::cout << watch.channels_text(now);
      return kExitNo;
    }
    if (vm.count("json"))
      std::cout << watch.json(now).dump(2) << "\n";
    else if (!live)
      std::cout << watch.text(now);
    return kExitOk;
  });
}

}  // namespace sda::cli
