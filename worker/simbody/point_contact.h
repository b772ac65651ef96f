// A contact force of our own for Simbody (SimulationSettings::point_contact): points on each
// box's edges and each can's rims and sides press into the convex shapes of the other objects
// and of the environment (half-spaces, boxes). Each point in contact is a linear spring with a
// critically damped dashpot along the shape's normal, and a tangential spring to an anchor
// that holds until the friction cone is reached, so a resting contact sticks instead of
// creeping. The springs start one rest depth outside the surface: an object placed touching
// is already held, instead of falling into its contact and sliding as it lands. The anchors are auto-update discrete
// state: the integrator takes the ones computed at the start of each step. Why, and what it costs:
// docs/physics-validation.md. Internal to worker/simbody.
#pragma once

#include <functional>
#include <vector>

#include "Simbody.h"

namespace sda {

// A convex shape in the frame `at` of the body that carries it.
struct PointContactShape {
  enum class Kind { box, cylinder, half_space };
  Kind kind = Kind::box;
  SimTK::Vec3 half{0};  // box: half extents; cylinder along z: (radius, radius, half length)
  SimTK::Transform at;  // half-space: filling z < 0 of this frame, its normal +z
};

// One body that meets others through points: an object, or a part of the environment on Ground
// (immovable: mass 0).
struct PointContactBody {
  SimTK::MobilizedBodyIndex body;
  PointContactShape shape;
  std::vector<SimTK::Vec3> points;  // on the shape's surface, in the body's frame
  double friction = 0.6;
  double mass = 0;         // [kg]; 0: immovable
  double stiffness = 0;    // [N/m] per point; the pair takes the harmonic mean, or the object's alone
  int support_points = 1;  // the points it rests on along one face: its weight's share per point
  double radius = 0;       // [m] of a sphere about the shape's frame holding every point; 0: unbounded
};

// Points along every edge of a box of half extents `half`, no farther apart than `spacing`,
// corners included.
std::vector<SimTK::Vec3> box_edge_points(const SimTK::Vec3& half, double spacing);
// Points on both rims of a can along z (`around` on each) and on `around` lines along its side,
// no farther apart than `spacing`.
std::vector<SimTK::Vec3> can_points(double radius, double half_length, int around, double spacing);

class PointContact : public SimTK::Force::Custom::Implementation {
 public:
  PointContact(const SimTK::GeneralForceSubsystem& forces, const SimTK::SimbodyMatterSubsystem& matter,
               std::vector<PointContactBody> bodies, double rest_depth, double damping_ratio, double tangential_ratio);

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces, SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
  void realizeTopology(SimTK::State& state) const override;

  // The net force on the bodies `held` says are held, from their contacts with the others
  // (the gripper's load): needs the state realised to Velocity.
  SimTK::Vec3 net_force_on(const SimTK::State& state, const std::function<bool(SimTK::MobilizedBodyIndex)>& held) const;

 private:
  // Calls `apply(owner, shape, point in Ground, force on the owner there)` for every point in
  // contact, and records the anchors the contacts leave. A template, called in point_contact.cc
  // only: through std::function the calls cost a twentieth of a 24-carton container's time.
  template <typename Apply>
  void for_each_contact(const SimTK::State& state, const Apply& apply) const;

  // A run of consecutive points (along one edge, mostly) and the box about them in the body's
  // frame: a run whose box does not reach a shape has no point that does, so is skipped whole.
  struct PointRun {
    int first = 0, count = 0;
    SimTK::Vec3 centre{0}, half{0};
  };
  const SimTK::GeneralForceSubsystem& forces_;
  const SimTK::SimbodyMatterSubsystem& matter_;
  std::vector<PointContactBody> bodies_;
  std::vector<std::vector<PointRun>> runs_;  // per body: its points in runs, then the whole as one last
  double rest_depth_;
  double damping_ratio_;
  double tangential_ratio_;
  mutable SimTK::DiscreteVariableIndex anchors_;
};

}  // namespace sda
