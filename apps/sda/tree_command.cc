// sda tree REPORT: the search tree of a plan report as Graphviz DOT, on standard output.
#include <iostream>

#include "apps/sda/commands.h"
#include "common/util/text_file.h"
#include "coordinator/report/plan_page.h"

namespace sda::cli {

int tree_command(const std::vector<std::string>& args) {
  if (args.size() != 1 || args[0] == "--help" || args[0] == "-h") {
    std::cerr << "usage: sda tree REPORT > tree.dot   (then: dot -Tsvg tree.dot -o tree.svg)\n";
    return args.size() == 1 ? kExitOk : kExitError;
  }
  std::string text;
  try {
    text = read_text_file(args[0]);  // its error names the file
    std::cout << tree_dot(text);
    return kExitOk;
  } catch (const std::exception& e) {
    std::cerr << "sda tree: " << (text.empty() ? "" : args[0] + ": ") << e.what() << "\n";
    return kExitError;
  }
}

}  // namespace sda::cli
