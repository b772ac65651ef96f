// The error a scene file that cannot be used raises: every problem found, each one naming the
// file, line, key and what is wrong.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace sda {

struct SceneProblem {
  std::string file;
  int line = 0;     // 1-based; 0 when no line applies (a geometric check of the whole scene)
  std::string key;  // path of the offending key, e.g. "objects[2].mass"
  std::string message;

  std::string to_string() const;  // "file:line: key: message"
};

class SceneError : public std::runtime_error {
 public:
  explicit SceneError(std::vector<SceneProblem> problems);
  const std::vector<SceneProblem>& problems() const { return problems_; }

 private:
  std::vector<SceneProblem> problems_;
};

}  // namespace sda
