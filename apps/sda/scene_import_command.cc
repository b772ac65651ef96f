// sda scene import FILE.sdf|FILE.urdf -o OUT: a scene file from a robotics world description.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "apps/cli/command.h"
#include "apps/cli/usage_error.h"
#include "apps/sda/commands.h"
#include "common/scene/scene_error.h"
#include "common/scene/scene_loader.h"
#include "common/scene/scene_writer.h"
#include "common/scene_import/scene_import.h"
#include "common/util/text_file.h"

namespace po = boost::program_options;

namespace sda::cli {
namespace {

// "-x", "+y", "z" or "X,Y,Z".
Eigen::Vector3d access_direction(const std::string& text) {
  const std::string axes = "xyz";
  if (text.size() <= 2 && !text.empty() && axes.find(text.back()) != std::string::npos &&
      (text.size() == 1 || text[0] == '+' || text[0] == '-')) {
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    d[static_cast<Eigen::Index>(axes.find(text.back()))] = text[0] == '-' ? -1 : 1;
    return d;
  }
  Eigen::Vector3d d;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%lf,%lf,%lf%c", &d.x(), &d.y(), &d.z(), &tail) == 3 && d.allFinite() &&
      d.norm() > 1e-9)
    return d.normalized();
  throw UsageError("--access must be an axis (-x, +y, …) or a direction X,Y,Z, not '" + text + "'");
}

}  // namespace

int scene_import_command(const std::vector<std::string>& args) {
  struct Flags {
    std::string output, access = "-x";
    double margin = 0.1;
  };
  auto f = std::make_shared<Flags>();
  Command command{"sda scene import", "sda scene import FILE.sdf|FILE.urdf -o OUT",
                  "a scene file from an SDFormat world or a URDF file", "file"};
  command.notes =
      "\nSDFormat: static models are the environment (planes, boxes, meshes), every other model\n"
      "one object (one link with one collision: box, cylinder or mesh), nested models included;\n"
      "mass from <inertial>, friction from the ODE <mu>, gravity must be 9.81 m/s² along -z.\n"
      "URDF: links fixed to a root link named 'world' are the environment, links on floating\n"
      "joints from it objects. Mesh paths resolve against the file that names them; package://\n"
      "and model:// URIs are refused. Nothing is written when an element cannot be mapped: each\n"
      "is named with its file, line and XML path. The scene is not settled: run `sda scene\n"
      "settle` on it (docs/scene-format.md#from-sdformat-and-urdf). exit codes: 0 written, 1 the\n"
      "file cannot be mapped, 2 error\n";
  command.options = [f](po::options_description& o) {
    o.add_options()("output,o", po::value(&f->output), "the scene file to write")(
        "access", po::value(&f->access)->default_value(f->access),
        "the direction the robot reaches from: an axis (-x, +y, …) or X,Y,Z")(
        "margin", po::value(&f->margin)->default_value(f->margin),
        "[m] the workspace: the box around every object and environment box or mesh, this much wider");
  };
  command.run = [f](const CommandLine& line) {
    if (f->output.empty()) throw UsageError("expected -o OUT");
    if (!(f->margin >= 0 && f->margin <= 10)) throw UsageError("--margin must be in [0, 10] m");
    const std::filesystem::path input = line.vm["file"].as<std::string>();
    ImportSettings settings;
    settings.access = access_direction(f->access);
    settings.workspace_margin = f->margin;
    const std::filesystem::path output(f->output);
    settings.scene_dir = output.has_parent_path() ? output.parent_path() : ".";
    if (!std::filesystem::is_directory(settings.scene_dir))
      throw UsageError("-o " + output.string() + ": the folder " + settings.scene_dir.string() + " does not exist");
    ImportedScene imported;
    try {
      imported = import_scene(input, settings);
    } catch (const SceneError& e) {
      for (const auto& p : e.problems()) std::cerr << p.to_string() << "\n";
      std::cerr << e.problems().size() << " problem(s); nothing written\n";
      return kExitNo;
    }
    const std::string yaml = scene_yaml(imported.scene);
    try {  // every check a scene file gets (overlaps, limits), before anything is written
      parse_scene(yaml, output.string(), settings.scene_dir);
    } catch (const SceneError& e) {
      for (const auto& p : e.problems()) std::cerr << p.to_string() << "\n";
      std::cerr << "the imported scene fails its checks; nothing written\n";
      return kExitNo;
    }
    write_text_file(output, "# Imported by `sda scene import` from " + input.string() + "\n" + yaml);
    std::printf("%s: %s, %zu objects, %zu environment parts, from %s\n", output.string().c_str(),
                imported.scene.name.c_str(), imported.scene.objects.size(), imported.scene.environment.size(),
                input.string().c_str());
    for (const std::string& note : imported.notes) std::printf("  note: %s\n", note.c_str());
    return kExitOk;
  };
  return run_command(command, args);
}

}  // namespace sda::cli
