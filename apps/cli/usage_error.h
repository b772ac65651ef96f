// A command-line flag with a bad value: run_guarded prints the message, which names the flag.
#pragma once

#include <stdexcept>

namespace sda::cli {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace sda::cli
