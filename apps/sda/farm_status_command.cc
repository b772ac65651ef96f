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
#include <memory>

#include "apps/cli/command.h"
#include "apps/cli/farm_key_flag.h"
#include "apps/cli/lcm_url.h"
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

struct StatusFlags {
  std::string url, farm_id = "sda";
  double seconds = 3;
  bool json = false, from_log = false, seconds_given = false;
  std::optional<std::string> key_file;  // --farm-key, when given
};

// Nothing was heard: say what was, and what might be the reason.
int nothing_heard(const FarmWatch& watch, const LcmBus& bus, const StatusFlags& f, bool keyed, double took) {
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%.1f", took);
  std::cerr << "sda farm status: nothing heard from farm '" << f.farm_id << "' on " << bus.url() << " in " << seconds
            << " s" << refusals(bus) << "\n";
  if (keyed && !f.from_log && bus.refused(SealRefusal::stale) > 0)
    std::cerr << "sda farm status: messages older than a minute are refused live; if this is a log played "
                 "back, give --from-log\n";
  // Without a key, a keyed farm's messages do not decode: their tag follows the message.
  bool farm_channels = false;
  for (const auto& [channel, counted] : watch.channels()) farm_channels |= channel.rfind("SDA_", 0) == 0;
  if (!keyed && farm_channels && bus.malformed() > 0)
    std::cerr << "sda farm status: a keyed farm is talking on this bus (" << bus.malformed()
              << " of its messages did not decode without the key): give --farm-key FILE\n";
  if (!watch.channels().empty()) std::cout << watch.channels_text(seconds_now());
  return kExitNo;
}

int farm_status(const StatusFlags& f) {
  if (!(f.seconds > 0) || f.seconds > 86400) throw UsageError("--seconds must be in (0, 86400]");
  LcmBus bus(lcm_url(f.url));
  const std::optional<FarmKey> key = farm_key_from(f.key_file);
  if (key) bus.authenticate_with(*key, f.from_log);
  const double start = seconds_now();
  FarmWatch watch(f.farm_id, start);
  on_heartbeat(bus, [&](const Heartbeat& m) { watch.heard(m, seconds_now()); });
  on_progress(bus, [&](const Progress& m) { watch.heard(m, seconds_now()); });
  on_plan_summary(bus, [&](const PlanSummary& m) { watch.heard(m, seconds_now()); });
  bus.count_every_channel([&](const std::string& channel, std::size_t bytes) { watch.counted(channel, bytes); });
  // On a terminal, the table refreshes in place every second until Ctrl-C (or --seconds).
  const bool live = isatty(STDOUT_FILENO) && !f.json;
  const double until = start + (live && !f.seconds_given ? 86400 : f.seconds);
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  // Said once subscribed, so that a script can start a player (or a farm) after it, not a guess later.
  std::cerr << "sda farm status: listening on " << bus.url() << " for "
            << (until - start >= 86400 ? std::string("as long as it runs") : std::to_string(until - start) + " s")
            << "\n";
  for (double next_draw = start + 1; !interrupted && seconds_now() < until;) {
    bus.handle(static_cast<int>(std::clamp((std::min(until, next_draw) - seconds_now()) * 1000, 1.0, 100.0)));
    if (live && seconds_now() >= next_draw) {
      std::cout << "\033[H\033[2J" << watch.text(seconds_now()) << "\n(Ctrl-C to stop)\n" << std::flush;
      next_draw += 1;
    }
  }
  if (watch.empty()) return nothing_heard(watch, bus, f, key.has_value(), seconds_now() - start);
  if (f.json)
    std::cout << watch.json(seconds_now()).dump(2) << "\n";
  else if (!live)
    std::cout << watch.text(seconds_now());
  return kExitOk;
}

}  // namespace

int farm_status_command(const std::vector<std::string>& args) {
  auto f = std::make_shared<StatusFlags>();
  Command command{"sda farm status", "sda farm status", "the coordinators, workers and channels of a running farm"};
  command.notes = "\nExit codes: 0 something was heard, 1 nothing on the control plane, 2 error.\n";
  command.options = [f](po::options_description& o) {
    o.add_options()("lcm-url", po::value(&f->url), "control plane (default: $LCM_DEFAULT_URL, else udpm multicast)")(
        "farm-id", po::value(&f->farm_id)->default_value(f->farm_id), "the farm to show; \"\" shows every farm")(
        "seconds", po::value(&f->seconds)->notifier([f](double) { f->seconds_given = true; }),
        "listen this long (default: 3; on a terminal, refresh until Ctrl-C)")(
        "json", po::bool_switch(&f->json), "print one JSON object instead of the table")(
        "farm-key", farm_key_value(f->key_file), "the farm's key, for an authenticated farm (default: $SDA_FARM_KEY)")(
        "from-log", po::bool_switch(&f->from_log),
        "the bus carries a log played back (lcm-logplayer): a keyed farm's messages are checked by their "
        "tag and each sender's counter order, not the clock, since a log is old by design");
  };
  command.run = [f](const CommandLine&) { return farm_status(*f); };
  return run_command(command, args);
}

}  // namespace sda::cli
