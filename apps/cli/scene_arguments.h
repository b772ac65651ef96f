// Command lines of the form `PROGRAM SCENE [OPTIONS]`: the options plus one positional scene.
#pragma once

#include <boost/program_options.hpp>
#include <string>
#include <vector>

namespace sda::cli {

// Parses `args` with `options` plus positional arguments stored under `positional_name` (at most
// `max_positional`; −1 for any number, as a vector<string>). Throws boost::program_options::error.
boost::program_options::variables_map parse_arguments(const std::vector<std::string>& args,
                                                      const boost::program_options::options_description& options,
                                                      const std::string& positional_name, int max_positional = 1);

// Parses and notifies; the scene, if given, is vm["scene"]. Throws boost::program_options::error.
boost::program_options::variables_map parse_scene_arguments(const std::vector<std::string>& args,
                                                            const boost::program_options::options_description& options);

}  // namespace sda::cli
