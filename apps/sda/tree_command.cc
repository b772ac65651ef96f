// sda tree REPORT: the search tree of a plan report as Graphviz DOT, on standard output.
#include <iostream>

#include "apps/cli/command.h"
#include "apps/sda/commands.h"
#include "common/util/text_file.h"
#include "coordinator/report/plan_page.h"

namespace sda::cli {

int tree_command(const std::vector<std::string>& args) {
  Command command{"sda tree", "sda tree REPORT", "the search tree of a plan report as Graphviz DOT", "report"};
  command.notes = "\nusage: sda tree REPORT > tree.dot   (then: dot -Tsvg tree.dot -o tree.svg)\n";
  command.run = [](const CommandLine& line) {
    const std::string report = line.vm["report"].as<std::string>();
    const std::string text = read_text_file(report);  // its error names the file
    try {
      std::cout << tree_dot(text);
    } catch (const std::exception& e) {
      throw std::runtime_error(report + ": " + e.what());
    }
    return kExitOk;
  };
  return run_command(command, args);
}

}  // namespace sda::cli
