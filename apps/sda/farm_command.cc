// sda farm keygen -o FILE [--force]: a new farm key, readable by its owner only.
#include <sys/stat.h>

#include <boost/program_options.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>

#include "apps/cli/scene_arguments.h"
#include "apps/sda/commands.h"
#include "common/farm/farm_key.h"

namespace po = boost::program_options;

namespace sda::cli {

int farm_command(const std::vector<std::string>& args) {
  std::string output;
  bool force = false;
  po::options_description options("sda farm keygen -o FILE — a new key for an authenticated farm (docs/security.md)");
  options.add_options()("help,h", "print this help")("output,o", po::value(&output), "where to write the key")(
      "force", po::bool_switch(&force), "replace FILE if it exists");
  if (!args.empty() && args[0] == "status") return farm_status_command({args.begin() + 1, args.end()});
  if (args.empty() || args[0] != "keygen") {
    std::cerr << "sda farm: expected `sda farm keygen -o FILE` or `sda farm status`\n" << options;
    return kExitError;
  }
  try {
    const po::variables_map vm = parse_arguments({args.begin() + 1, args.end()}, options, "");
    if (vm.count("help")) {
      std::cout << options << "\nGive the file to sda-coordinator and every sda-worker with --farm-key FILE, or its\n"
                << "text in $SDA_FARM_KEY. Exit codes: 0 written, 2 error.\n";
      return kExitOk;
    }
  } catch (const po::error& e) {
    std::cerr << "sda farm keygen: " << e.what() << "\n" << options;
    return kExitError;
  }
  if (output.empty()) {
    std::cerr << "sda farm keygen: expected -o FILE\n" << options;
    return kExitError;
  }
  if (std::filesystem::exists(output) && !force) {
    std::cerr << "sda farm keygen: " << output << " exists; --force replaces it (and locks out the farm's workers)\n";
    return kExitError;
  }
  try {
    const std::string text = to_text(generate_farm_key());
    const mode_t old = umask(077);  // created readable by its owner only
    std::ofstream out(output, std::ios::trunc);
    umask(old);
    out << text;
    out.close();
    if (!out) throw std::runtime_error("cannot write " + output);
    std::filesystem::permissions(output, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
  } catch (const std::exception& e) {
    std::cerr << "sda farm keygen: " << e.what() << "\n";
    return kExitError;
  }
  std::cout << "farm key written to " << output << " (mode 600)\n";
  return kExitOk;
}

}  // namespace sda::cli
