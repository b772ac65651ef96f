// sda scene check FILE...
#include <iostream>

#include "apps/cli/command.h"
#include "apps/sda/commands.h"
#include "common/scene/scene_error.h"
#include "common/scene/scene_loader.h"
#include "common/scene/scene_summary.h"

namespace sda::cli {

int scene_check_command(const std::vector<std::string>& args) {
  Command command{"sda scene check", "sda scene check FILE...", "validate scene files and summarise them", "files"};
  command.max_positional = -1;
  command.notes = "\nexit codes: 0 every scene valid, 1 a scene has problems, 2 usage error\n";
  command.run = [](const CommandLine& line) {
    int exit_code = kExitOk;
    for (const auto& file : line.vm["files"].as<std::vector<std::string>>()) {
      try {
        print_scene_summary(load_scene(file), std::cout);
        std::cout << "OK\n";
      } catch (const SceneError& e) {
        std::cerr << e.what() << "\n" << file << ": " << e.problems().size() << " problem(s); scene not usable\n";
        exit_code = kExitNo;
      }
    }
    return exit_code;
  };
  return run_command(command, args);
}

}  // namespace sda::cli
