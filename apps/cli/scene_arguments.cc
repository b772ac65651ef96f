#include "apps/cli/scene_arguments.h"

namespace po = boost::program_options;

namespace sda::cli {

po::variables_map parse_scene_arguments(const std::vector<std::string>& args, const po::options_description& options) {
  po::options_description hidden;
  hidden.add_options()("scene", po::value<std::string>(), "");
  po::options_description all;
  all.add(options).add(hidden);
  po::positional_options_description positional;
  positional.add("scene", 1);
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(all).positional(positional).run(), vm);
  po::notify(vm);
  return vm;
}

}  // namespace sda::cli
