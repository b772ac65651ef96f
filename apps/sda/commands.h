// The `sda` subcommands. Each takes the arguments after its name and returns the exit code;
// each is written as a Command (apps/cli/command.h), and apps/sda/main.cc lists them.
#pragma once

#include <string>
#include <vector>

#include "apps/cli/exit_codes.h"
#include "apps/cli/plan_run.h"
#include "coordinator/execute/closed_loop.h"
#include "worker/generator/pile_generator.h"

namespace sda::cli {

// sda scene check FILE...: 0 all valid, 1 a scene has problems, 2 usage.
int scene_check_command(const std::vector<std::string>& args);
// sda scene generate -o FILE: 0 written, 2 error.
int scene_generate_command(const std::vector<std::string>& args);
// sda scene settle FILE -o OUT: 0 written, 1 it does not rest, 2 error.
int scene_settle_command(const std::vector<std::string>& args);
// sda scene export SCENE --mjcf -o OUT: 0 written, 2 error.
int scene_export_command(const std::vector<std::string>& args);
// sda scene import FILE -o OUT: 0 written, 1 the file cannot be mapped, 2 error.
int scene_import_command(const std::vector<std::string>& args);
// sda predict SCENE --active NAME: 0 accepted, 1 rejected, 2 error.
int predict_command(const std::vector<std::string>& args);
// sda compare-engines SCENE...: 0 the engines agree on every removal, 1 not, 2 error.
int compare_engines_command(const std::vector<std::string>& args);
// sda plan SCENE: 0 a plan was found, 1 none without an infinite-cost step, 2 error.
int plan_command(const std::vector<std::string>& args);

// sda view REPORT -o FILE: 0 written, 2 error.
int view_command(const std::vector<std::string>& args);
// sda tree REPORT: 0 printed, 2 error.
int tree_command(const std::vector<std::string>& args);
// sda replay LOG: 0 the plan finished, 1 the log ends before, 2 error.
int replay_command(const std::vector<std::string>& args);
// sda farm keygen -o FILE: 0 written, 2 error.
int farm_keygen_command(const std::vector<std::string>& args);
// sda farm status: 0 something was heard, 1 nothing, 2 error.
int farm_status_command(const std::vector<std::string>& args);
// sda execute SCENE --policy P: 0 emptied, 1 stuck, 2 error.
int execute_command(const std::vector<std::string>& args);
// sda benchmark: 0 done, 2 error.
int benchmark_command(const std::vector<std::string>& args);
// The closed-loop settings the execute flags (shared with sda benchmark) ask for. Throws UsageError.
ExecutionSettings execution_settings(const PlanRun& run, const std::string& noise, const std::string& replan,
                                     std::uint64_t seed, int perception_draws);
// --perception-draws N in 1..1000, for sda execute and sda benchmark. Throws UsageError.
void check_perception_draws(int draws);
// --perception-draws's help.
inline constexpr const char* kPerceptionDrawsHelp =
    "noisy perceptions drawn at a step until one comes to rest; if none does, the step is decided on the true "
    "poses (counted in the report)";
// sda serve: 0 stopped, 2 error.
int serve_command(const std::vector<std::string>& args);
// sda request SCENE: 0 planned, 1 nothing removable, 2 error.
int request_command(const std::vector<std::string>& args);
// sda experiment SCENE...: 0 done, 2 error.
int experiment_command(const std::vector<std::string>& args);

}  // namespace sda::cli
