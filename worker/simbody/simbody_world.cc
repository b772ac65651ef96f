#include "worker/simbody/simbody_world.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "common/scene/mass_properties.h"
#include "worker/simbody/contact_meshes.h"

namespace sda {
namespace {

using namespace SimTK;

Vec3 to_simtk(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

Transform to_simtk(const Pose& p) {
  const Eigen::Quaterniond& q = p.orientation;
  return {Rotation(Quaternion(q.w(), q.x(), q.y(), q.z())), to_simtk(p.position)};
}

Pose from_simtk(const Transform& x) {
  const Quaternion q = x.R().convertRotationToQuaternion();
  Pose p;
  p.position = {x.p()[0], x.p()[1], x.p()[2]};
  p.orientation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  return p;
}

PolygonalMesh to_simtk(const TriangleMesh& mesh) {
  PolygonalMesh out;
  for (const auto& v : mesh.vertices) out.addVertex(to_simtk(v));
  for (const auto& t : mesh.triangles) {
    Array_<int> face;
    for (int i : t) face.push_back(i);
    out.addFace(face);
  }
  return out;
}

ContactMaterial material(double stiffness, double friction, const SimulationSettings& s) {
  return {stiffness, s.dissipation, friction, friction * s.dynamic_friction_ratio, 0};
}

}  // namespace

SimbodyWorld::SimbodyWorld(const Scene& scene, const Configuration& configuration, const SimulationSettings& settings,
                           const GraspPlan* grasp, int active)
    : matter_(system_), forces_(system_), tracker_(system_), contact_(system_, tracker_) {
  contact_.setTransitionVelocity(settings.transition_velocity);
  Force::UniformGravity(forces_, matter_, Vec3(0, 0, -9.81));
  static_clique_ = ContactSurface::createNewContactClique();
  point_clique_ = ContactSurface::createNewContactClique();
  int active_slot = -1;
  for (std::size_t i = 0; i < configuration.objects.size(); ++i) {
    const SceneObject& object = scene.objects[configuration.objects[i]];
    add_object(object, settings);
    start_poses_.push_back(configuration.poses[i]);
    if (configuration.objects[i] == active) active_slot = static_cast<int>(i);
  }
  add_environment(scene, settings);  // after the objects: half-spaces join the box cliques
  if (settings.point_contact) add_point_contact(settings);
  if (grasp) add_gripper(scene, *grasp, active_slot, settings);
  start_integrator(settings);
}

void SimbodyWorld::start_integrator(const SimulationSettings& settings) {
  // A step too small for the step-rate cap could only stall: settling has no cap of its own.
  if (settings.fixed_step > 0 && settings.fixed_step * settings.max_step_rate < 1)
    throw std::invalid_argument((std::ostringstream() << "fixed_step_s " << settings.fixed_step
                                                      << " takes more steps a second than max_step_rate_per_s "
                                                      << settings.max_step_rate << " allows")
                                    .str());
  if (settings.fixed_step > 0)
    integrator_ = std::make_unique<SemiExplicitEulerIntegrator>(system_, settings.fixed_step);
  else if (settings.implicit_integrator) {
    integrator_ = std::make_unique<CPodesIntegrator>(system_, CPodes::BDF, CPodes::Newton);
    // CPodes' own cap, 500 steps a call, was reached (and printed to stderr) in a stack held on
    // an incline, whose 10 ms between two recordings took over 500 steps once; the step-rate cap
    // of the simulation judges a stall instead.
    constexpr int kImplicitStepsPerCall = 5000;
    integrator_->setInternalStepLimit(kImplicitStepsPerCall);
  } else
    integrator_ = std::make_unique<SemiExplicitEuler2Integrator>(system_);
  integrator_->setAccuracy(settings.accuracy);
  // Land exactly on every recording and event time, so that samples are integrated states
  // and the grasp switches on one. Letting it step freely and interpolate saved 3.5 % of the steps
  // at 6 objects and cost more at 2: not worth inexact samples.
  integrator_->setAllowInterpolation(false);
  integrator_->setMaximumStepSize(settings.max_step);
  integrator_->initialize(initial_state());
}

// stepTo returns once without advancing after initialize (StartOfContinuousInterval, i.e. after
// every grasp and release), and may return early at an internal step limit: it is called until
// the time is reached, to within a rounding error: CPodes may stop that short of it, and asked
// again it refuses ("tout too close to t0", printed to stderr).
void SimbodyWorld::step_to(double t) {
  constexpr int kMaxCalls = 8;
  const double reached = t - 1e-12 * std::max(1.0, std::abs(t));
  for (int call = 0; integrator_->getTime() < reached; ++call) {
    if (call == kMaxCalls)
      throw std::runtime_error("the integrator did not reach t = " + std::to_string(t) + " s in " +
                               std::to_string(kMaxCalls) + " calls");
    integrator_->stepTo(t);
    if (integrator_->isSimulationOver())
      throw std::runtime_error(integrator_->getTerminationReasonString(integrator_->getTerminationReason()));
  }
}

std::int64_t SimbodyWorld::steps() const { return steps_before_ + integrator_->getNumStepsTaken(); }

void SimbodyWorld::add_object(const SceneObject& object, const SimulationSettings& settings) {
  const Eigen::Matrix3d inertia = unit_inertia(object.shape);
  const UnitInertia unit(inertia(0, 0), inertia(1, 1), inertia(2, 2), inertia(0, 1), inertia(0, 2), inertia(1, 2));
  Body::Rigid body(MassProperties(object.mass, Vec3(0), unit));
  const ContactCliqueId clique = ContactSurface::createNewContactClique();
  object_cliques_.push_back(clique);
  // With point contact a box or a can meets the others through points; its Simbody surfaces
  // stay for the gripper alone.
  const bool by_points = settings.point_contact && !std::holds_alternative<MeshShape>(object.shape);
  PointContactBody points;
  points.friction = object.friction;
  points.mass = object.mass;
  const ContactMaterial foundation = material(settings.foundation_stiffness, object.friction, settings);
  if (const auto* box = std::get_if<BoxShape>(&object.shape)) {
    // Two surfaces (docs/simulation.md): a Brick for exact corner support on half-spaces, and a
    // mesh for every other pair (Simbody tracks no Brick–Brick or Brick–Mesh contact).
    const Vec3 half = to_simtk(box->size / 2);
    // With point contact, no Brick: it would still meet half-spaces.
    if (!by_points)
      body.addContactSurface(
          Transform(),
          ContactSurface(ContactGeometry::Brick(half), material(settings.brick_stiffness, object.friction, settings)));
    const auto mesh = PolygonalMesh::createBrickMesh(half, settings.box_mesh_resolution);
    ContactSurface& box_mesh = body.updContactSurface(body.addContactSurface(
        Transform(), ContactSurface(ContactGeometry::TriangleMesh(mesh), foundation, settings.foundation_thickness)));
    box_mesh.joinClique(clique);
    if (by_points) {
      points.shape = {PointContactShape::Kind::box, half, Transform()};
      points.points = box_edge_points(half, settings.point_spacing);
      // It rests on its largest face: the points around that face (across its smallest axis).
      const int thin = half[0] <= half[1] && half[0] <= half[2] ? 0 : half[1] <= half[2] ? 1 : 2;
      points.support_points = static_cast<int>(std::count_if(points.points.begin(), points.points.end(),
                                                             [&](const Vec3& p) { return p[thin] == half[thin]; }));
      points.radius = half.norm();
      box_mesh.joinClique(point_clique_);
    }
    box_cliques_.push_back(clique);
  } else if (const auto* can = std::get_if<CylinderShape>(&object.shape)) {
    // An 18-gon rolls like a can (a 12-gon rolls like a polygon). Simbody's own cylinder mesh of
    // that outline has 360 faces for a 12 cm can; can_mesh has 216 (contact_meshes.h).
    const int segments = std::max(1, static_cast<int>(std::lround(can->length / settings.can_segment_length)));
    const auto mesh = can_mesh(can->radius, can->length / 2, settings.can_sides, segments, settings.can_rim_ring);
    ContactSurface& can_surface = body.updContactSurface(body.addContactSurface(
        Transform(), ContactSurface(ContactGeometry::TriangleMesh(mesh), foundation, settings.foundation_thickness)));
    can_surface.joinClique(clique);
    if (by_points) {
      points.shape = {PointContactShape::Kind::cylinder, Vec3(can->radius, can->radius, can->length / 2), Transform()};
      points.points = can_points(can->radius, can->length / 2, settings.can_rim_points, settings.point_spacing);
      points.support_points = settings.can_rim_points;
      points.radius = std::hypot(can->radius, can->length / 2);
      can_surface.joinClique(point_clique_);
    }
  } else {
    const auto& mesh = std::get<MeshShape>(object.shape).mesh;
    body.addContactSurface(Transform(), ContactSurface(ContactGeometry::TriangleMesh(to_simtk(mesh)), foundation,
                                                       settings.foundation_thickness)
                                            .joinClique(clique));
  }
  bodies_.emplace_back(matter_.Ground(), Transform(), body, Transform());
  if (by_points) {
    points.body = bodies_.back().getMobilizedBodyIndex();
    // Each point's spring carries its share of the object's weight at the rest depth.
    points.stiffness = object.mass * 9.81 / (settings.point_rest_depth * points.support_points);
    point_bodies_.push_back(std::move(points));
  }
}

void SimbodyWorld::add_environment(const Scene& scene, const SimulationSettings& settings) {
  Body& ground = matter_.Ground().updBody();
  for (const auto& part : scene.environment) {
    if (const auto* plane = std::get_if<PlaneShape>(&part.geometry)) {
      // A HalfSpace fills x > 0 of its frame with outward normal −x: turn −x onto the normal.
      const Transform at(Rotation(UnitVec3(to_simtk(-plane->normal)), XAxis), to_simtk(plane->normal * plane->offset));
      ContactSurface surface(ContactGeometry::HalfSpace(), material(settings.brick_stiffness, part.friction, settings));
      surface.joinClique(static_clique_);
      for (auto c : box_cliques_) surface.joinClique(c);  // boxes meet planes through their Brick only
      if (settings.point_contact) {
        surface.joinClique(point_clique_);
        PointContactBody plane_points;
        plane_points.body = GroundIndex;
        // The points' half-space fills z < 0 of its frame: turn +z onto the normal.
        plane_points.shape = {
            PointContactShape::Kind::half_space, Vec3(0),
            Transform(Rotation(UnitVec3(to_simtk(plane->normal)), ZAxis), to_simtk(plane->normal * plane->offset))};
        plane_points.friction = part.friction;
        point_bodies_.push_back(plane_points);
      }
      ground.addContactSurface(at, surface);
    } else {
      const PolygonalMesh mesh =
          std::holds_alternative<BoxShape>(part.geometry)
              ? brick_mesh(to_simtk(std::get<BoxShape>(part.geometry).size / 2), settings.environment_face_size)
              : to_simtk(std::get<MeshShape>(part.geometry).mesh);
      ContactSurface& surface = ground.updContactSurface(ground.addContactSurface(
          to_simtk(part.pose), ContactSurface(ContactGeometry::TriangleMesh(mesh),
                                              material(settings.foundation_stiffness, part.friction, settings),
                                              settings.foundation_thickness)));
      surface.joinClique(static_clique_);
      if (settings.point_contact && std::holds_alternative<BoxShape>(part.geometry)) {
        surface.joinClique(point_clique_);
        const Vec3 half = to_simtk(std::get<BoxShape>(part.geometry).size / 2);
        PointContactBody box_points;
        box_points.body = GroundIndex;
        box_points.shape = {PointContactShape::Kind::box, half, to_simtk(part.pose)};
        // On Ground: the points in Ground's frame.
        for (const Vec3& p : box_edge_points(half, settings.point_spacing))
          box_points.points.push_back(to_simtk(part.pose) * p);
        box_points.friction = part.friction;
        box_points.radius = half.norm();
        point_bodies_.push_back(std::move(box_points));
      }
    }
  }
}

void SimbodyWorld::add_point_contact(const SimulationSettings& settings) {
  auto* force = new PointContact(forces_, matter_, std::move(point_bodies_), settings.point_rest_depth,
                                 settings.point_damping_ratio, settings.point_tangential_ratio);
  Force::Custom(forces_, force);  // takes ownership
  point_contact_ = force;
}

namespace {

// Drives the gripper's translation along its planned path.
class PathMotion : public Motion::Custom::Implementation {
 public:
  explicit PathMotion(GripperPath path) : path_(std::move(path)) {}
  Implementation* clone() const override { return new PathMotion(*this); }
  Motion::Level getLevel(const State&) const override { return Motion::Position; }
  void calcPrescribedPosition(const State& s, int nq, Real* q) const override {
    copy(path_.position(s.getTime()), nq, q);
  }
  void calcPrescribedPositionDot(const State& s, int nq, Real* q) const override {
    copy(path_.velocity(s.getTime()), nq, q);
  }
  void calcPrescribedPositionDotDot(const State& s, int nq, Real* q) const override {
    copy(path_.acceleration(s.getTime()), nq, q);
  }

 private:
  static void copy(const Eigen::Vector3d& v, int n, Real* out) {
    for (int i = 0; i < n && i < 3; ++i) out[i] = v[i];
  }
  GripperPath path_;
};

// Drives a grasped object: its planned pose, translated with the gripper from the grasp on.
// A Free mobiliser's q is the orientation quaternion, then the position.
class CarriedMotion : public Motion::Custom::Implementation {
 public:
  CarriedMotion(GripperPath path, const Pose& planned, const Eigen::Vector3d& grasp_position)
      : path_(std::move(path)), planned_(planned), grasp_position_(grasp_position) {}
  Implementation* clone() const override { return new CarriedMotion(*this); }
  Motion::Level getLevel(const State&) const override { return Motion::Position; }
  void calcPrescribedPosition(const State& s, int nq, Real* q) const override {
    const Eigen::Quaterniond& r = planned_.orientation;
    const Eigen::Vector3d p = planned_.position + path_.position(s.getTime()) - grasp_position_;
    write(nq, q, {r.w(), r.x(), r.y(), r.z()}, p);
  }
  void calcPrescribedPositionDot(const State& s, int nq, Real* qdot) const override {
    write(nq, qdot, {0, 0, 0, 0}, path_.velocity(s.getTime()));
  }
  void calcPrescribedPositionDotDot(const State& s, int nq, Real* qdotdot) const override {
    write(nq, qdotdot, {0, 0, 0, 0}, path_.acceleration(s.getTime()));
  }

 private:
  static void write(int nq, Real* out, const Eigen::Vector4d& rotation, const Eigen::Vector3d& position) {
    if (nq != 7) throw std::logic_error("a carried object needs a quaternion Free mobiliser (7 q)");
    for (int i = 0; i < 4; ++i) out[i] = rotation[i];
    for (int i = 0; i < 3; ++i) out[4 + i] = position[i];
  }
  GripperPath path_;
  Pose planned_;
  Eigen::Vector3d grasp_position_;
};

}  // namespace

void SimbodyWorld::add_gripper(const Scene& scene, const GraspPlan& grasp, int active_slot,
                               const SimulationSettings& settings) {
  const Vec3 half = to_simtk(scene.gripper.box.size / 2);
  Body::Rigid body(MassProperties(1.0, Vec3(0), UnitInertia::brick(half)));
  const Eigen::Quaterniond& q = grasp.paddle_orientation;
  ContactSurface paddle(ContactGeometry::TriangleMesh(PolygonalMesh::createBrickMesh(half, 2)),
                        material(settings.foundation_stiffness, kDefaultFriction, settings),
                        settings.foundation_thickness);
  // Never the environment (the plan avoids it) nor the active object: that contact pushed the
  // object before the grasp and threw it at release (docs/simulation.md).
  paddle.joinClique(static_clique_).joinClique(object_cliques_[active_slot]);
  body.addContactSurface(Transform(Rotation(Quaternion(q.w(), q.x(), q.y(), q.z())), Vec3(0)), paddle);
  gripper_ = std::make_unique<MobilizedBody::Translation>(matter_.Ground(), Transform(), body, Transform());
  Motion::Custom(*gripper_, new PathMotion(grasp.path));
  gripper_start_ = grasp.path.position(0);
  // While grasped, the object moves with the gripper, held where it was planned to be grasped.
  // Prescribing its motion is what a weld to a prescribed gripper does, without the constraint
  // solve (that was 10 % of the wall time while carrying).
  carried_ = std::make_unique<Motion::Custom>(
      bodies_[active_slot], new CarriedMotion(grasp.path, start_poses_[active_slot], grasp.grasp_position));
  carried_->setDisabledByDefault(true);
  active_body_ = bodies_[active_slot].getMobilizedBodyIndex();
}

State SimbodyWorld::initial_state() {
  State state = system_.realizeTopology();
  for (std::size_t i = 0; i < bodies_.size(); ++i) bodies_[i].setQToFitTransform(state, to_simtk(start_poses_[i]));
  if (gripper_) gripper_->setQToFitTranslation(state, to_simtk(gripper_start_));
  return state;
}

std::vector<Pose> SimbodyWorld::object_poses() const {
  const State& state = integrator_->getState();
  std::vector<Pose> poses;
  for (const auto& b : bodies_) poses.push_back(from_simtk(b.getBodyTransform(state)));
  return poses;
}

Pose SimbodyWorld::gripper_pose() const {
  return gripper_ ? from_simtk(gripper_->getBodyTransform(integrator_->getState())) : Pose{};
}

double SimbodyWorld::gripper_contact_force(bool grasped) const {
  if (!gripper_) return 0;
  const State& state = integrator_->getState();
  system_.realize(state, Stage::Velocity);  // contact forces are known from here on
  const MobilizedBodyIndex paddle = gripper_->getMobilizedBodyIndex();
  const ContactSnapshot& contacts = tracker_.getActiveContacts(state);
  Vec3 net(0);
  for (int i = 0; i < contact_.getNumContactForces(state); ++i) {
    const ContactForce& force = contact_.getContactForce(state, i);
    const Contact& contact = contacts.getContactById(force.getContactId());
    if (contact.isEmpty()) continue;
    const MobilizedBodyIndex body1 = tracker_.getMobilizedBody(contact.getSurface1()).getMobilizedBodyIndex();
    const MobilizedBodyIndex body2 = tracker_.getMobilizedBody(contact.getSurface2()).getMobilizedBodyIndex();
    auto held = [&](MobilizedBodyIndex b) { return b == paddle || (grasped && b == active_body_); };
    if (held(body1) == held(body2)) continue;  // neither, or the paddle on what it carries
    const Vec3& on_surface2 = force.getForceOnSurface2()[1];
    if (held(body2))
      net += on_surface2;
    else
      net -= on_surface2;
  }
  if (point_contact_)
    net += point_contact_->net_force_on(
        state, [&](MobilizedBodyIndex b) { return b == paddle || (grasped && b == active_body_); });
  return net.norm();
}

// Restarts integration from the current state with the grasp switched (initialize realises
// the state, so a grasped object starts on its prescribed motion).
void SimbodyWorld::set_grasped(bool grasped) {
  if (!carried_) return;
  State state = integrator_->getState();
  if (grasped)
    carried_->enable(state);
  else
    carried_->disable(state);
  steps_before_ += integrator_->getNumStepsTaken();
  integrator_->initialize(state);
}

}  // namespace sda
