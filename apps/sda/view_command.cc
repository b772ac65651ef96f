// sda view REPORT -o plan.html: the plan as a self-contained page (scene in 3-D, each step
// replayed from its recorded trajectories, the search tree).
#include <iostream>
#include <memory>

#include "apps/cli/command.h"
#include "apps/cli/usage_error.h"
#include "apps/sda/commands.h"
#include "common/util/text_file.h"
#include "coordinator/report/plan_page.h"

namespace po = boost::program_options;

namespace sda::cli {

int view_command(const std::vector<std::string>& args) {
  auto out = std::make_shared<std::string>();
  Command command{"sda view", "sda view REPORT -o plan.html", "the plan as a page that opens from disk", "report"};
  command.notes = "\nThe report comes from sda plan --report (add --record-trajectories to replay the steps).\n";
  command.options = [out](po::options_description& o) {
    o.add_options()("output,o", po::value(out.get()), "the HTML file to write");
  };
  command.run = [out](const CommandLine& line) {
    if (out->empty()) throw UsageError("expected `sda view REPORT -o plan.html`");
    const std::string report = line.vm["report"].as<std::string>();
    const std::string text = read_text_file(report);  // its error names the file
    std::string page;
    try {
      page = plan_page_html(text);
    } catch (const std::exception& e) {
      throw std::runtime_error(report + ": " + e.what());
    }
    write_text_file(*out, page);
    std::cout << "wrote " << *out << " (" << page.size() / 1024 << " KiB)\n";
    return kExitOk;
  };
  return run_command(command, args);
}

}  // namespace sda::cli
