// sda replay LOG [--report FILE] [--plan-id ID]: the plan and the timeline of a farm run, from
// the lcm-logger log of its control plane.
#include <iostream>
#include <memory>
#include <optional>

#include "apps/cli/command.h"
#include "apps/cli/farm_key_flag.h"
#include "apps/sda/commands.h"
#include "common/util/text_file.h"
#include "coordinator/farm/log_replay.h"

namespace po = boost::program_options;

namespace sda::cli {
namespace {

struct ReplayFlags {
  std::string report, plan_id;
  std::optional<std::string> key_file;  // --farm-key, when given
};

int replay(const std::string& log, const ReplayFlags& f) {
  const std::optional<FarmKey> key = farm_key_from(f.key_file);
  const Replay replay = replay_log(log, f.plan_id, key ? &*key : nullptr);
  std::cout << replay_summary(replay);
  if (replay.unauthenticated)
    std::cout << replay.unauthenticated << " messages without " << (key ? "this farm key's tag" : "a farm key")
              << " skipped\n";
  if (!f.report.empty()) {
    write_text_file(f.report, replay_report_json(replay, log));
    std::cout << "report: " << f.report << "\n";
  }
  return replay.finished ? kExitOk : kExitNo;
}

}  // namespace

int replay_command(const std::vector<std::string>& args) {
  auto f = std::make_shared<ReplayFlags>();
  Command command{"sda replay", "sda replay LOG", "the plan and timeline of a farm run, from its lcm-logger log",
                  "log"};
  command.notes =
      "\nRecord the log with: lcm-logger --lcm-url=URL --flush-interval=50 farm.lcmlog\n"
      "Exit codes: 0 the plan finished in the log, 1 the log ends before it did, 2 error.\n";
  command.options = [f](po::options_description& o) {
    o.add_options()("report", po::value(&f->report), "write the rebuilt report (JSON) here")(
        "plan-id", po::value(&f->plan_id), "the plan to replay (default: the last one that finished in the log)")(
        "farm-key", farm_key_value(f->key_file), "the farm key of a keyed farm's log (default: $SDA_FARM_KEY)");
  };
  command.run = [f](const CommandLine& line) { return replay(line.vm["log"].as<std::string>(), *f); };
  return run_command(command, args);
}

}  // namespace sda::cli
