#include "common/scene/scene_error.h"

namespace sda {
namespace {

std::string join(const std::vector<SceneProblem>& problems) {
  std::string text;
  for (const auto& p : problems) text += (text.empty() ? "" : "\n") + p.to_string();
  return text;
}

}  // namespace

std::string SceneProblem::to_string() const {
  std::string where = file;
  if (line > 0) where += ":" + std::to_string(line);
  return where + ": " + (key.empty() ? "" : key + ": ") + message;
}

SceneError::SceneError(std::vector<SceneProblem> problems)
    : std::runtime_error(join(problems)), problems_(std::move(problems)) {}

}  // namespace sda
