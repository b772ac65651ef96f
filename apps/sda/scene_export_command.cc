// sda scene export SCENE --mjcf -o OUT: the scene as MuJoCo reads it, to open in MuJoCo's own
// viewer (its `simulate` program) or to compare with what the planner simulates.
#include <cstdio>
#include <memory>

#include "apps/cli/command.h"
#include "apps/cli/usage_error.h"
#include "apps/sda/commands.h"
#include "common/scene/scene_loader.h"
#include "common/util/text_file.h"
#include "worker/engines/engines.h"

namespace po = boost::program_options;

namespace sda::cli {

int scene_export_command(const std::vector<std::string>& args) {
  struct Flags {
    bool mjcf = false;
    std::string output;
  };
  auto f = std::make_shared<Flags>();
  Command command{"sda scene export", "sda scene export SCENE --mjcf -o OUT", "the scene as another simulator reads it",
                  "scene"};
  command.notes =
      "\nThe MJCF document is the one the MuJoCo engine simulates: the environment as static geoms,\n"
      "each object a free body (object0, object1, … in the scene's order, its name in a comment\n"
      "beside it) at the pose the scene file gives. exit codes: 0 written, 2 error\n";
  command.options = [f](po::options_description& o) {
    o.add_options()("mjcf", po::bool_switch(&f->mjcf), "write MuJoCo's MJCF (the one format so far)")(
        "output,o", po::value(&f->output), "the file to write");
  };
  command.run = [f](const CommandLine& line) {
    if (!f->mjcf) throw UsageError("name the format: --mjcf");
    if (f->output.empty()) throw UsageError("expected -o OUT");
    const Scene scene = load_scene(line.vm["scene"].as<std::string>());
    write_text_file(f->output, mujoco_document(scene));
    std::printf("%s: %s, %zu objects, %zu environment parts, as MJCF\n", f->output.c_str(), scene.name.c_str(),
                scene.objects.size(), scene.environment.size());
    return kExitOk;
  };
  return run_command(command, args);
}

}  // namespace sda::cli
