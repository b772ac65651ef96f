#include "common/scene_import/imported_body.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "common/scene/mesh_file.h"
#include "common/util/overloaded.h"

namespace sda {
namespace {

std::string shape_kind(const ImportedGeometry& g) {
  return std::visit(Overloaded{[](const BoxShape&) { return std::string("box"); },
                               [](const CylinderShape&) { return std::string("cylinder"); },
                               [](const ImportedPlane&) { return std::string("plane"); },
                               [](const ImportedMesh&) { return std::string("mesh"); },
                               [](const UnmappedGeometry& u) { return u.kind; }},
                    g);
}

// A mesh's file, as the scene file in `dir` names it: relative where it can be.
std::string named_from(const std::filesystem::path& file, const std::filesystem::path& dir) {
  std::error_code error;
  const auto absolute_file = std::filesystem::weakly_canonical(std::filesystem::absolute(file), error);
  const auto absolute_dir = std::filesystem::weakly_canonical(std::filesystem::absolute(dir), error);
  if (error) return file.string();
  const auto relative = absolute_file.lexically_relative(absolute_dir);
  return relative.empty() ? absolute_file.string() : relative.string();
}

}  // namespace

Pose placed(const Pose& outer, const Pose& inner) {
  Pose p;
  p.position = outer * inner.position;
  p.orientation = (outer.orientation * inner.orientation).normalized();
  return p;
}

std::string short_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

void SceneAssembly::problem(const SceneProblem& at, const std::string& message) {
  SceneProblem p = at;
  p.message = message;
  problems_.push_back(std::move(p));
}

std::optional<MeshShape> SceneAssembly::mesh(const ImportedCollision& c) {
  const auto& m = std::get<ImportedMesh>(c.geometry);
  MeshShape shape;
  shape.scale = m.scale;
  shape.file = named_from(m.file, settings_.scene_dir);
  try {
    shape.mesh = load_mesh_file(m.file, m.scale);
  } catch (const std::exception& e) {
    problem(c.at, e.what());
    return std::nullopt;
  }
  if (signed_volume(shape.mesh) < 0) flip_winding(shape.mesh);  // the loader does the same
  const Eigen::Vector3d centroid = volume_centroid(shape.mesh);
  translate(shape.mesh, -centroid);
  shape.file_origin = -centroid;
  return shape;
}

void SceneAssembly::add_environment(const ImportedBody& body, Scene& scene) {
  for (const ImportedCollision& c : body.collisions) {
    EnvironmentPart part;
    part.name = body.collisions.size() == 1 ? body.name : body.name + "/" + c.name;
    part.pose = c.pose;
    if (c.friction) part.friction = *c.friction;
    without_friction_ += !c.friction;
    if (const auto* b = std::get_if<BoxShape>(&c.geometry)) {
      part.geometry = *b;
    } else if (const auto* p = std::get_if<ImportedPlane>(&c.geometry)) {
      PlaneShape plane;
      plane.normal = (c.pose.orientation * p->normal).normalized();
      plane.offset = plane.normal.dot(c.pose.position);
      part.geometry = plane;
    } else if (std::holds_alternative<ImportedMesh>(c.geometry)) {
      auto m = mesh(c);
      if (!m) continue;
      part.pose.position -= part.pose.orientation * m->file_origin;  // the centroid's pose
      part.geometry = std::move(*m);
    } else {
      problem(c.at, "a static " + shape_kind(c.geometry) +
                        " cannot be part of the environment, which is planes, boxes and meshes");
      continue;
    }
    scene.environment.push_back(std::move(part));
  }
}

void SceneAssembly::add_object(const ImportedBody& body, Scene& scene) {
  if (body.refused > 0) return;  // what it has is named already
  if (body.collisions.size() != 1) {
    problem(body.at, "has " + std::to_string(body.collisions.size()) +
                         " collisions: an object is one shape (box, cylinder or mesh)");
    return;
  }
  if (!body.mass) {
    problem(body.at, "gives no inertial mass: an object needs one");
    return;
  }
  const ImportedCollision& c = body.collisions.front();
  SceneObject object;
  object.name = body.name;
  object.mass = *body.mass;
  object.pose = c.pose;
  if (c.friction) object.friction = *c.friction;
  without_friction_ += !c.friction;
  if (const auto* b = std::get_if<BoxShape>(&c.geometry)) {
    object.shape = *b;
  } else if (const auto* cylinder = std::get_if<CylinderShape>(&c.geometry)) {
    object.shape = *cylinder;
  } else if (std::holds_alternative<ImportedMesh>(c.geometry)) {
    auto m = mesh(c);
    if (!m) return;
    object.pose.position -= object.pose.orientation * m->file_origin;
    object.shape = std::move(*m);
  } else {
    problem(c.at, "an object's " + shape_kind(c.geometry) + " has no sdafarm shape (box, cylinder or mesh)");
    return;
  }
  scene.objects.push_back(std::move(object));
}

ImportedScene SceneAssembly::assemble(const std::string& name, const std::vector<ImportedBody>& bodies) {
  ImportedScene out;
  Scene& scene = out.scene;
  scene.name = name;
  scene.description = "imported from " + source_;
  scene.source = source_;
  scene.access.direction = settings_.access.normalized();
  for (const ImportedBody& body : bodies) {
    if (body.fixed)
      add_environment(body, scene);
    else
      add_object(body, scene);
  }
  // Neither format has a workspace: every object and environment box or mesh, and a margin.
  Eigen::Vector3d low = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), high = -low;
  const auto cover = [&](const Shape& shape, const Pose& pose) {
    for (const Eigen::Vector3d& p : hull_points(shape)) {
      const Eigen::Vector3d w = pose.position + pose.orientation * p;
      low = low.cwiseMin(w);
      high = high.cwiseMax(w);
    }
  };
  for (const SceneObject& o : scene.objects) cover(o.shape, o.pose);
  for (const EnvironmentPart& part : scene.environment) {
    if (const auto* b = std::get_if<BoxShape>(&part.geometry)) cover(*b, part.pose);
    if (const auto* m = std::get_if<MeshShape>(&part.geometry)) cover(*m, part.pose);
  }
  if (scene.objects.empty()) problems_.push_back({source_, 0, "", "has no free model or link: no object to plan for"});
  if (!problems_.empty()) throw SceneError(problems_);
  scene.workspace.min = low - Eigen::Vector3d::Constant(settings_.workspace_margin);
  scene.workspace.max = high + Eigen::Vector3d::Constant(settings_.workspace_margin);
  // A ground plane is where a fall ends: drop costs count the fall to it (docs/costs.md#drops).
  for (const EnvironmentPart& part : scene.environment)
    if (const auto* plane = std::get_if<PlaneShape>(&part.geometry); plane && plane->normal.z() > 0.999)
      scene.drops.floor = std::max(scene.drops.floor.value_or(plane->offset), plane->offset);
  if (scene.drops.floor)
    notes_.push_back("drops fall to the ground plane at z = " + short_number(*scene.drops.floor) + " m");
  if (without_friction_ > 0)
    notes_.push_back(std::to_string(without_friction_) +
                     " collision(s) give no friction coefficient: " + short_number(kDefaultFriction) + " used");
  notes_.push_back("workspace: the box around every object and environment box or mesh, " +
                   short_number(settings_.workspace_margin) + " m wider on every side; access from " +
                   "the direction given (-x by default): neither is in the file");
  out.notes = notes_;
  return out;
}

}  // namespace sda
