// A command's body with its errors turned into a message on stderr and kExitError: the one
// place where a program's exceptions end.
#pragma once

#include <exception>
#include <iostream>
#include <string>

#include "apps/cli/exit_codes.h"
#include "common/scene/scene_error.h"

namespace sda::cli {

template <class Body>
int run_guarded(const std::string& program, Body&& body) {
  try {
    return body();
  } catch (const SceneError& e) {
    std::cerr << e.what() << "\n";  // names the file, line and key already
  } catch (const std::exception& e) {
    std::cerr << program << ": " << e.what() << "\n";
  }
  return kExitError;
}

}  // namespace sda::cli
