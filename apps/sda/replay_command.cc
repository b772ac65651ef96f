// sda replay LOG [--report FILE] [--plan-id ID]: the plan and the timeline of a farm run, from
// the lcm-logger log of its control plane.
#include <boost/program_options.hpp>

#include <iostream>
#include <optional>

#include "apps/cli/farm_key_flag.h"
#include "apps/cli/scene_arguments.h"
#include "apps/sda/commands.h"
#include "common/util/text_file.h"
#include "coordinator/farm/log_replay.h"

namespace po = boost::program_options;

namespace sda::cli {

int replay_command(const std::vector<std::string>& args) {
  std::string log, report, plan_id;
  std::optional<std::string> key_file;  // --farm-key, when given
  po::options_description options("sda replay LOG — the plan and timeline of a farm run, from its lcm-logger log");
  options.add_options()("help,h", "print this help")("report", po::value(&report),
                                                     "write the rebuilt report (JSON) here")(
      "plan-id", po::value(&plan_id), "the plan to replay (default: the last one that finished in the log)")(
      "farm-key", farm_key_value(key_file), "the farm key of a keyed farm's log (default: $SDA_FARM_KEY)");
  try {
    const po::variables_map vm = parse_arguments(args, options, "log");
    if (vm.count("log")) log = vm["log"].as<std::string>();
    if (vm.count("help")) {
      std::cout << options << "\nRecord the log with: lcm-logger --lcm-url=URL --flush-interval=50 farm.lcmlog\n"
                << "Exit codes: 0 the plan finished in the log, 1 the log ends before it did, 2 error.\n";
      return kExitOk;
    }
  } catch (const po::error& e) {
    std::cerr << "sda replay: " << e.what() << "\n" << options;
    return kExitError;
  }
  if (log.empty()) {
    std::cerr << "sda replay: expected `sda replay LOG`\n" << options;
    return kExitError;
  }
  try {
    const std::optional<FarmKey> key = farm_key_from(key_file);
    const Replay replay = replay_log(log, plan_id, key ? &*key : nullptr);
    std::cout << replay_summary(replay);
    if (replay.unauthenticated)
      std::cout << replay.unauthenticated << " messages without " << (key ? "this farm key's tag" : "a farm key")
                << " skipped\n";
    if (!report.empty()) {
      write_text_file(report, replay_report_json(replay, log));
      std::cout << "report: " << report << "\n";
    }
    return replay.finished ? kExitOk : kExitNo;
  } catch (const std::exception& e) {
    std::cerr << "sda replay: " << e.what() << "\n";
    return kExitError;
  }
}

}  // namespace sda::cli
