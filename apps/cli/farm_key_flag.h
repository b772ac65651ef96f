// `--farm-key FILE` as an option whose absence and emptiness differ: absent falls back to
// $SDA_FARM_KEY, empty is an error (common/farm/farm_key.h's farm_key_from).
#pragma once

#include <boost/program_options.hpp>
#include <optional>
#include <string>

namespace sda::cli {

// The option's value semantic: `file` is set, once parsed and notified, only when it was given.
inline boost::program_options::typed_value<std::string>* farm_key_value(std::optional<std::string>& file) {
  return boost::program_options::value<std::string>()->notifier([&file](const std::string& v) { file = v; });
}

}  // namespace sda::cli
