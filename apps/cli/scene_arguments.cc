#include "apps/cli/scene_arguments.h"

namespace po = boost::program_options;

namespace sda::cli {

po::variables_map parse_arguments(const std::vector<std::string>& args, const po::options_description& options,
                                  const std::string& positional_name, int max_positional) {
  po::options_description hidden;
  if (max_positional == 1)
    hidden.add_options()(positional_name.c_str(), po::value<std::string>(), "");
  else
    hidden.add_options()(positional_name.c_str(), po::value<std::vector<std::string>>(), "");
  po::options_description all;
  all.add(options).add(hidden);
  po::positional_options_description positional;
  positional.add(positional_name.c_str(), max_positional);
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(all).positional(positional).run(), vm);
  po::notify(vm);
  return vm;
}

po::variables_map parse_scene_arguments(const std::vector<std::string>& args, const po::options_description& options) {
  return parse_arguments(args, options, "scene");
}

}  // namespace sda::cli
