// One way to write a command. A command gives its usage, what it does, its options (bound to its
// own variables), its positional arguments and a `run` on the parsed arguments; run_command()
// does the rest for every one of them, sda's subcommands and the two daemons alike: parsing,
// --help, usage errors and exit codes, and what `run` throws becomes a message and exit 2.
#pragma once

#include <boost/program_options.hpp>

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace sda::cli {

// What a command's `run` is given.
struct CommandLine {
  const boost::program_options::variables_map& vm;  // the scene (or other positional) under its name
  const std::vector<std::string>& args;             // as typed after the command's name
  const std::string& name;                          // "sda plan": how its messages begin
};

struct Command {
  Command(std::string name_, std::string usage_, std::string summary_, std::string positional_ = "")
      : name(std::move(name_)),
        usage(std::move(usage_)),
        summary(std::move(summary_)),
        positional(std::move(positional_)) {}

  std::string name;     // "sda plan", "sda-worker"
  std::string usage;    // "sda plan SCENE": also what a missing positional argument is told
  std::string summary;  // "the removal order that disturbs the other objects least"
  // Positional arguments, stored under this name ("" for none): one as a string, or with
  // max_positional −1 any number as a vector<string>. Required unless optional_positional.
  std::string positional;
  int max_positional = 1;
  bool optional_positional = false;
  std::string missing = "";  // what a missing positional argument is told ("" : "expected `usage`")
  std::string notes;         // printed after the options by --help: exit codes, examples
  std::function<void(boost::program_options::options_description&)> options;  // adds its own
  std::function<int(const CommandLine&)> run;
};

// Parses `args` for `command` and runs it: its exit code, kExitOk after --help, kExitError after
// a usage error (the message and the options on stderr) or an exception out of `run`.
int run_command(const Command& command, const std::vector<std::string>& args);

}  // namespace sda::cli
