// sda farm keygen -o FILE [--force]: a new farm key, readable by its owner only.
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "apps/cli/command.h"
#include "apps/cli/usage_error.h"
#include "apps/sda/commands.h"
#include "common/farm/farm_key.h"

namespace po = boost::program_options;

namespace sda::cli {

namespace {

void write_key(const std::string& output, bool force) {
  if (output.empty()) throw UsageError("expected -o FILE");
  if (std::filesystem::exists(output) && !force)
    throw UsageError(output + " exists; --force replaces it (and locks out the farm's workers)");
  const std::string text = to_text(generate_farm_key());
  const mode_t old = umask(077);  // created readable by its owner only
  std::ofstream out(output, std::ios::trunc);
  umask(old);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write " + output);
  std::filesystem::permissions(output, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
  std::cout << "farm key written to " << output << " (mode 600)\n";
}

}  // namespace

int farm_keygen_command(const std::vector<std::string>& args) {
  auto output = std::make_shared<std::string>();
  auto force = std::make_shared<bool>(false);
  Command command{"sda farm keygen", "sda farm keygen -o FILE",
                  "a new key for an authenticated farm (docs/security.md)"};
  command.notes =
      "\nGive the file to sda-coordinator and every sda-worker with --farm-key FILE, or its\n"
      "text in $SDA_FARM_KEY. Exit codes: 0 written, 2 error.\n";
  command.options = [output, force](po::options_description& o) {
    o.add_options()("output,o", po::value(output.get()), "where to write the key")(
        "force", po::bool_switch(force.get()), "replace FILE if it exists");
  };
  command.run = [output, force](const CommandLine&) {
    write_key(*output, *force);
    return kExitOk;
  };
  return run_command(command, args);
}

}  // namespace sda::cli
