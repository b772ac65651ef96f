// sda view REPORT -o plan.html: the plan as a self-contained page (scene in 3-D, each step
// replayed from its recorded trajectories, the search tree).
#include <boost/program_options.hpp>

#include <iostream>

#include "apps/cli/scene_arguments.h"
#include "apps/sda/commands.h"
#include "common/util/text_file.h"
#include "coordinator/report/plan_page.h"

namespace po = boost::program_options;

namespace sda::cli {

int view_command(const std::vector<std::string>& args) {
  std::string report, out;
  po::options_description options("sda view REPORT -o plan.html — the plan as a page that opens from disk");
  options.add_options()("help,h", "print this help")("output,o", po::value(&out), "the HTML file to write");
  try {
    const po::variables_map vm = parse_arguments(args, options, "report");
    if (vm.count("report")) report = vm["report"].as<std::string>();
    if (vm.count("help")) {
      std::cout << options
                << "\nThe report comes from sda plan --report (add --record-trajectories to replay the steps).\n";
      return kExitOk;
    }
  } catch (const po::error& e) {
    std::cerr << "sda view: " << e.what() << "\n" << options;
    return kExitError;
  }
  if (report.empty() || out.empty()) {
    std::cerr << "sda view: expected `sda view REPORT -o plan.html`\n" << options;
    return kExitError;
  }
  std::string text;
  try {
    text = read_text_file(report);  // its error names the file
    const std::string page = plan_page_html(text);
    write_text_file(out, page);
    std::cout << "wrote " << out << " (" << page.size() / 1024 << " KiB)\n";
    return kExitOk;
  } catch (const std::exception& e) {
    std::cerr << "sda view: " << (text.empty() ? "" : report + ": ") << e.what() << "\n";
    return kExitError;
  }
}

}  // namespace sda::cli
