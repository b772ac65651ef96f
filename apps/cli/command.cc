#include "apps/cli/command.h"

#include <iostream>

#include "apps/cli/exit_codes.h"
#include "apps/cli/run_guarded.h"
#include "apps/cli/scene_arguments.h"

namespace po = boost::program_options;

namespace sda::cli {

int run_command(const Command& command, const std::vector<std::string>& args) {
  po::options_description options(command.usage + " — " + command.summary);
  options.add_options()("help,h", "print this help");
  if (command.options) command.options(options);
  po::variables_map vm;
  try {
    // Without positional arguments, any one is refused ("too many positional options").
    vm = command.positional.empty() ? parse_arguments(args, options, "unexpected", 0)
                                    : parse_arguments(args, options, command.positional, command.max_positional);
  } catch (const po::error& e) {
    std::cerr << command.name << ": " << e.what() << "\n" << options;
    return kExitError;
  }
  if (vm.count("help")) {
    std::cout << options << command.notes;
    return kExitOk;
  }
  if (!command.positional.empty() && !command.optional_positional && !vm.count(command.positional)) {
    std::cerr << command.name << ": "
              << (command.missing.empty() ? "expected `" + command.usage + "`" : command.missing) << "\n"
              << options;
    return kExitError;
  }
  return run_guarded(command.name, [&] { return command.run({vm, args, command.name}); });
}

}  // namespace sda::cli
