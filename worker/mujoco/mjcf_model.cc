#include "worker/mujoco/mjcf_model.h"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "common/geometry/convex_hull.h"
#include "common/scene/mass_properties.h"

namespace sda {
namespace {

// Every number to the bit, so that the model is the configuration exactly.
std::string num(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

std::string vec(const Eigen::Vector3d& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }

std::string quat(const Eigen::Quaterniond& q) {  // MuJoCo's order: w x y z
  return num(q.w()) + " " + num(q.x()) + " " + num(q.y()) + " " + num(q.z());
}

std::string placed(const Pose& pose) {
  return " pos=\"" + vec(pose.position) + "\" quat=\"" + quat(pose.orientation) + "\"";
}

// MuJoCo's contact takes the larger of two geoms' friction (Simbody's the harmonic mean: the
// same where they are equal). condim 3: sliding friction only, as in Simbody.
std::string friction(double mu) { return " friction=\"" + num(mu) + " 0 0\" condim=\"3\""; }

// A mesh is collided as its convex hull: refuse one the hull would fatten.
void require_convex(const TriangleMesh& mesh, const std::string& what) {
  const double enclosed = std::abs(signed_volume(mesh));
  const double hull = convex_hull_volume(mesh.vertices);
  if (hull > enclosed * 1.01 + 1e-12)
    throw std::invalid_argument(what + " is not convex (its convex hull is " +
                                std::to_string(std::lround(100 * (hull / enclosed - 1))) +
                                " % larger), and MuJoCo collides a mesh as its hull: use --engine simbody, "
                                "or split it into convex parts");
}

// The scene's name for a body, for a reader of the document (MuJoCo ignores comments). "--" may
// not appear in an XML comment.
std::string comment(std::string name) {
  for (std::size_t at = name.find("--"); at != std::string::npos; at = name.find("--", at)) name.replace(at, 2, "- -");
  if (!name.empty() && name.back() == '-') name += ' ';
  return "  <!-- " + name + " -->";
}

std::string mesh_asset(const std::string& name, const TriangleMesh& mesh) {
  std::string out = "    <mesh name=\"" + name + "\" vertex=\"";
  for (const auto& v : mesh.vertices) out += vec(v) + " ";
  out += "\" face=\"";
  for (const auto& t : mesh.triangles)
    out += std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + " ";
  return out + "\"/>\n";
}

// The geom of an object's shape, in the body frame (the shape's centroidal frame).
std::string object_geom(const Shape& shape, const std::string& mesh_name, double mu) {
  if (const auto* box = std::get_if<BoxShape>(&shape))
    return "<geom type=\"box\" size=\"" + vec(box->size / 2) + "\"" + friction(mu) + "/>";
  if (const auto* can = std::get_if<CylinderShape>(&shape))
    return "<geom type=\"cylinder\" size=\"" + num(can->radius) + " " + num(can->length / 2) + "\"" + friction(mu) +
           "/>";
  return "<geom type=\"mesh\" mesh=\"" + mesh_name + "\"" + friction(mu) + "/>";
}

std::string inertial(const SceneObject& object) {
  const Eigen::Matrix3d i = object.mass * unit_inertia(object.shape);
  return "<inertial pos=\"0 0 0\" mass=\"" + num(object.mass) + "\" fullinertia=\"" + num(i(0, 0)) + " " +
         num(i(1, 1)) + " " + num(i(2, 2)) + " " + num(i(0, 1)) + " " + num(i(0, 2)) + " " + num(i(1, 2)) + "\"/>";
}

std::string environment_geom(const EnvironmentPart& part, const std::string& mesh_name) {
  const std::string name = " name=\"environment: " + part.name + "\"";
  if (const auto* plane = std::get_if<PlaneShape>(&part.geometry)) {
    // A plane geom is solid below its local z: turn z onto the outward normal.
    const Pose at{plane->normal * plane->offset,
                  Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), plane->normal)};
    return "<geom" + name + " type=\"plane\" size=\"0 0 1\"" + placed(at) + friction(part.friction) + "/>";
  }
  if (const auto* box = std::get_if<BoxShape>(&part.geometry))
    return "<geom" + name + " type=\"box\" size=\"" + vec(box->size / 2) + "\"" + placed(part.pose) +
           friction(part.friction) + "/>";
  return "<geom" + name + " type=\"mesh\" mesh=\"" + mesh_name + "\"" + placed(part.pose) + friction(part.friction) +
         "/>";
}

}  // namespace

std::string mjcf_model(const Scene& scene, const Configuration& configuration, const SimulationSettings& s,
                       const GraspPlan* grasp, int active) {
  const int bodies = static_cast<int>(configuration.objects.size()) + (grasp ? 1 : 0);
  // 2.2 allocates its buffers once, from these sizes (and a dense njmax² matrix): a box resting
  // on others has up to 8 contacts per neighbour; elliptic contacts take 3 rows, pyramidal 4.
  const int contacts = s.mujoco_contacts_per_body * (bodies + 1);
  const int rows = 4 * contacts + 6;
  std::string assets, world, bodies_xml;
  for (std::size_t i = 0; i < scene.environment.size(); ++i) {
    const EnvironmentPart& part = scene.environment[i];
    const std::string mesh_name = "environment" + std::to_string(i);
    if (const auto* mesh = std::get_if<MeshShape>(&part.geometry)) {
      require_convex(mesh->mesh, "environment part '" + part.name + "'");
      assets += mesh_asset(mesh_name, mesh->mesh);
    }
    world += "    " + environment_geom(part, mesh_name) + "\n";
  }
  int active_slot = -1;
  for (std::size_t i = 0; i < configuration.objects.size(); ++i) {
    const SceneObject& object = scene.objects.at(configuration.objects[i]);
    const std::string body = "object" + std::to_string(i);
    if (const auto* mesh = std::get_if<MeshShape>(&object.shape)) {
      require_convex(mesh->mesh, "object '" + object.name + "'");
      assets += mesh_asset(body, mesh->mesh);
    }
    if (configuration.objects[i] == active) active_slot = static_cast<int>(i);
    bodies_xml += "    <body name=\"" + body + "\"" + placed(configuration.poses[i]) + "><freejoint/>" +
                  inertial(object) + object_geom(object.shape, body, object.friction) + "</body>" +
                  comment(object.name) + "\n";
  }
  std::string gripper, contact;
  if (grasp) {
    if (active_slot < 0) throw std::invalid_argument("the active object is not in the configuration");
    // The paddle never touches the environment (its path avoids it; a mocap body and the world
    // are never collided) nor the active object, which it holds (mujoco_world.cc prescribes it).
    gripper = "    <body name=\"gripper\" mocap=\"true\" pos=\"" + vec(grasp->path.position(0)) +
              "\"><geom type=\"box\" size=\"" + vec(scene.gripper.box.size / 2) + "\" quat=\"" +
              quat(grasp->paddle_orientation) + "\"" + friction(kDefaultFriction) + "/></body>\n";
    const std::string held = "object" + std::to_string(active_slot);
    contact = "  <contact><exclude body1=\"gripper\" body2=\"" + held + "\"/></contact>\n";
  }
  return "<mujoco model=\"" + std::string("sdafarm") +
         "\">\n"
         "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
         "  <option timestep=\"" +
         num(s.mujoco_timestep) +
         "\" gravity=\"0 0 -9.81\" integrator=\"Euler\" solver=\"Newton\""
         " iterations=\"" +
         std::to_string(s.mujoco_iterations) + "\" tolerance=\"" + num(s.mujoco_tolerance) + "\" cone=\"" +
         (s.mujoco_elliptic_cone ? "elliptic" : "pyramidal") + "\" impratio=\"" + num(s.mujoco_impratio) +
         "\"/>\n"
         "  <default><geom solref=\"" +
         num(s.mujoco_contact_timeconst) +
         " 1\"/></default>\n"
         "  <size nconmax=\"" +
         std::to_string(contacts) + "\" njmax=\"" + std::to_string(rows) + "\"/>\n" +
         (assets.empty() ? "" : "  <asset>\n" + assets + "  </asset>\n") + "  <worldbody>\n" + world + bodies_xml +
         gripper + "  </worldbody>\n" + contact + "</mujoco>\n";
}

}  // namespace sda
