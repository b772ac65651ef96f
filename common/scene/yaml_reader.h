// Typed reads from a yaml-cpp tree that never throw: every problem is recorded with the file,
// line and key path, so a scene file's errors can all be reported at once. Used only by the
// scene loader's implementation.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "common/scene/scene_error.h"
#include "common/scene/scene_limits.h"

namespace sda {

class YamlReader {
 public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}

  void problem(const YAML::Node& at, const std::string& key, const std::string& message);
  void problem(const std::string& key, const std::string& message);  // no line applies
  bool ok() const { return problems_.empty(); }
  std::vector<SceneProblem>& problems() { return problems_; }

  // True if `node` is a map; reports every key it has that is not in `allowed`.
  bool expect_map(const YAML::Node& node, const std::string& path, std::initializer_list<const char*> allowed);
  bool expect_sequence(const YAML::Node& node, const std::string& path);

  // Fields of a map. A missing required field is a problem; a missing optional one is nullopt.
  std::optional<double> number(const YAML::Node& map, const char* field, const std::string& path, bool required);
  std::optional<double> positive(const YAML::Node& map, const char* field, const std::string& path, bool required);
  std::optional<std::string> text(const YAML::Node& map, const char* field, const std::string& path, bool required);
  // A list of exactly `n` finite numbers.
  std::optional<std::vector<double>> numbers(const YAML::Node& map, const char* field, const std::string& path,
                                             std::size_t n, bool required);
  std::optional<Eigen::Vector3d> vec3(const YAML::Node& map, const char* field, const std::string& path, bool required);
  // The same, each number also within `range`.
  std::optional<double> in_range(const YAML::Node& map, const char* field, const std::string& path, const Range& range,
                                 bool required);
  std::optional<Eigen::Vector3d> vec3_in(const YAML::Node& map, const char* field, const std::string& path,
                                         const Range& range, bool required);

 private:
  std::optional<double> scalar_number(const YAML::Node& node, const std::string& path);

  std::string file_;
  std::vector<SceneProblem> problems_;
};

std::string join_path(const std::string& path, const std::string& field);

}  // namespace sda
