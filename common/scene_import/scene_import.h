// Scenes from the files robotics worlds are written in: SDFormat worlds (Gazebo's, through
// libsdformat) and URDF files (through urdfdom). Neither library's types appear here.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/scene/scene.h"

namespace sda {

struct ImportSettings {
  // Neither format says where a robot reaches from or what its workspace is.
  Eigen::Vector3d access = -Eigen::Vector3d::UnitX();
  double workspace_margin = 0.1;  // [m] around every object and environment box or mesh
  // Mesh files are named relative to this folder: the folder the scene file is written to.
  std::filesystem::path scene_dir = ".";
};

struct ImportedScene {
  Scene scene;
  // What was assumed where the file said nothing ("3 collisions give no friction: 0.6 used").
  std::vector<std::string> notes;
};

// Static models and links become the environment, every other model one object (one link,
// one collision: box, cylinder or mesh). Throws SceneError naming every element that cannot
// be mapped (file:line: its XML path: why); nothing is half-imported.
ImportedScene import_sdf(const std::filesystem::path& file, const ImportSettings& settings);
// Links fixed to a root link named "world" become the environment; links on floating joints
// from it, objects. A URDF of one link is one object.
ImportedScene import_urdf(const std::filesystem::path& file, const ImportSettings& settings);
// By the file's extension: .sdf or .world, .urdf.
ImportedScene import_scene(const std::filesystem::path& file, const ImportSettings& settings);

}  // namespace sda
