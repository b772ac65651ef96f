// sda scene check FILE...
#include <boost/program_options.hpp>
#include <iostream>

#include "apps/sda/commands.h"
#include "common/scene/scene_error.h"
#include "common/scene/scene_loader.h"
#include "common/scene/scene_summary.h"

namespace po = boost::program_options;

namespace sda::cli {

int scene_command(const std::vector<std::string>& args) {
  if (!args.empty() && args[0] == "generate") return scene_generate_command({args.begin() + 1, args.end()});
  if (!args.empty() && args[0] == "settle") return scene_settle_command({args.begin() + 1, args.end()});
  po::options_description options("sda scene check FILE... — validate scene files and summarise them");
  options.add_options()("help,h", "print this help");
  po::options_description hidden;
  hidden.add_options()("action", po::value<std::string>(), "")("files", po::value<std::vector<std::string>>(), "");
  po::options_description all;
  all.add(options).add(hidden);
  po::positional_options_description positional;
  positional.add("action", 1).add("files", -1);

  po::variables_map vm;
  try {
    po::store(po::command_line_parser(args).options(all).positional(positional).run(), vm);
  } catch (const po::error& e) {
    std::cerr << "sda scene: " << e.what() << "\n" << options;
    return kExitError;
  }
  if (vm.count("help")) {
    std::cout << options << "\nexit codes: 0 every scene valid, 1 a scene has problems, 2 usage error\n";
    return kExitOk;
  }
  if (!vm.count("action") || vm["action"].as<std::string>() != "check" || !vm.count("files")) {
    std::cerr << "sda scene: expected `sda scene check FILE...`\n" << options;
    return kExitError;
  }
  int exit_code = kExitOk;
  for (const auto& file : vm["files"].as<std::vector<std::string>>()) {
    try {
      print_scene_summary(load_scene(file), std::cout);
      std::cout << "OK\n";
    } catch (const SceneError& e) {
      std::cerr << e.what() << "\n" << file << ": " << e.problems().size() << " problem(s); scene not usable\n";
      exit_code = kExitNo;
    }
  }
  return exit_code;
}

}  // namespace sda::cli
