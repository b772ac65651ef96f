#include "worker/simbody/point_contact.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace sda {

using namespace SimTK;

namespace {

// Where each sticking contact's tangential spring is tied: the point's position in the frame of
// the body it presses into, by (owner, point, shape) key, in ascending keys. The contacts are
// visited in that order, so the last call's anchors are read with a cursor and this call's
// appended, with no allocation once the vector has grown (a hash map's nodes cost a tenth of a
// 24-carton container's time in malloc and free).
using Anchors = std::vector<std::pair<std::uint64_t, Vec3>>;

// The anchor of two boxes' crossing edges: a point index past every real one.
constexpr int kEdgeCrossingPoint = -1;

std::uint64_t anchor_key(int owner, int point, int shape) {
  return (static_cast<std::uint64_t>(owner) << 48) | (static_cast<std::uint64_t>(shape) << 32) |
         static_cast<std::uint32_t>(point);
}

// Depth [m] of point q (in the shape's frame) inside the shape and the shape's outward normal
// there (in the shape's frame); depth ≤ 0 outside.
struct Penetration {
  double depth = 0;
  Vec3 normal{0, 0, 1};
};

// Faces whose planes a point is within this of the nearest one's are ties: a box's edge point
// resting exactly on another box's edge is as deep in its top face as in its side.
constexpr double kTie = 2e-3;  // [m]

// Among the faces that tie for nearest, the one facing `toward` (the owner's centre, in the
// shape's frame): the top face for a box resting on this one, the side for one beside it.
Penetration penetration(const PointContactShape& s, const Vec3& q, const Vec3& toward) {
  Penetration p;
  switch (s.kind) {
    case PointContactShape::Kind::half_space:
      p.depth = -q[2];
      return p;
    case PointContactShape::Kind::box: {
      Vec3 depth, normal_sign;
      for (int axis = 0; axis < 3; ++axis) {
        depth[axis] = s.half[axis] - std::abs(q[axis]);
        normal_sign[axis] = q[axis] < 0 ? -1 : 1;
      }
      const double nearest = std::min({depth[0], depth[1], depth[2]});
      int best = -1;
      for (int axis = 0; axis < 3; ++axis)
        if (depth[axis] <= nearest + kTie &&
            (best < 0 || normal_sign[axis] * toward[axis] > normal_sign[best] * toward[best]))
          best = axis;
      p.depth = depth[best];
      p.normal = Vec3(0);
      p.normal[best] = normal_sign[best];
      return p;
    }
    case PointContactShape::Kind::cylinder: {
      const double rho = std::hypot(q[0], q[1]);
      const double side = s.half[0] - rho, cap = s.half[2] - std::abs(q[2]);
      const Vec3 cap_normal(0, 0, q[2] < 0 ? -1 : 1);
      const Vec3 side_normal = rho > 0 ? Vec3(q[0] / rho, q[1] / rho, 0) : cap_normal;
      const bool use_side =
          std::abs(side - cap) <= kTie ? dot(side_normal, toward) > dot(cap_normal, toward) : side < cap;
      p.depth = use_side ? side : cap;
      p.normal = use_side ? side_normal : cap_normal;
      return p;
    }
  }
  return p;
}

}  // namespace

std::vector<Vec3> box_edge_points(const Vec3& half, double spacing) {
  std::vector<Vec3> points;
  for (int axis = 0; axis < 3; ++axis) {
    const int a = (axis + 1) % 3, b = (axis + 2) % 3;
    const int n = std::max(1, static_cast<int>(std::ceil(2 * half[axis] / spacing)));
    for (const double sa : {-1.0, 1.0})
      for (const double sb : {-1.0, 1.0})
        // Corners once: on the x edges only.
        for (int k = axis == 0 ? 0 : 1; k <= (axis == 0 ? n : n - 1); ++k) {
          Vec3 p;
          p[axis] = -half[axis] + 2 * half[axis] * k / n;
          p[a] = sa * half[a];
          p[b] = sb * half[b];
          points.push_back(p);
        }
  }
  return points;
}

std::vector<Vec3> can_points(double radius, double half_length, int around, double spacing) {
  std::vector<Vec3> points;
  const int along = std::max(1, static_cast<int>(std::ceil(2 * half_length / spacing)));
  for (int i = 0; i < around; ++i) {
    const double angle = 2 * Pi * i / around;
    const double x = radius * std::cos(angle), y = radius * std::sin(angle);
    for (int k = 0; k <= along; ++k) points.emplace_back(x, y, -half_length + 2 * half_length * k / along);
  }
  return points;
}

PointContact::PointContact(const GeneralForceSubsystem& forces, const SimbodyMatterSubsystem& matter,
                           std::vector<PointContactBody> bodies, double rest_depth, double damping_ratio,
                           double tangential_ratio)
    : forces_(forces),
      matter_(matter),
      bodies_(std::move(bodies)),
      rest_depth_(rest_depth),
      damping_ratio_(damping_ratio),
      tangential_ratio_(tangential_ratio) {
  // Runs of 8: an edge of a carton holds 5-25 points, so most runs lie along one edge, and the
  // few pairs of bodies that touch test the points near the contact only (a 24-carton container
  // spent 60 % of its time testing every point of every nearby pair).
  constexpr int kRun = 8;
  const auto run_of = [](const std::vector<Vec3>& points, int first, int count) {
    Vec3 low = points[first], high = points[first];
    for (int p = first + 1; p < first + count; ++p)
      for (int axis = 0; axis < 3; ++axis) {
        low[axis] = std::min(low[axis], points[p][axis]);
        high[axis] = std::max(high[axis], points[p][axis]);
      }
    return PointRun{first, count, (low + high) / 2, (high - low) / 2};
  };
  for (const PointContactBody& b : bodies_) {
    std::vector<PointRun> runs;
    const int n = static_cast<int>(b.points.size());
    for (int first = 0; first < n; first += kRun) runs.push_back(run_of(b.points, first, std::min(kRun, n - first)));
    if (n > 0) runs.push_back(run_of(b.points, 0, n));
    runs_.push_back(std::move(runs));
  }
}

namespace {

// Whether a box (centre, half extents) in a body's frame, placed in a shape's frame by `placed`,
// may hold a point that the shape's springs reach (`reach` beyond its surface): false only when
// every point in it is out of reach along one of the shape's axes. A box's or a can's face is
// chosen among ties (kTie), so a point up to kTie outside one face may still press on another.
bool may_reach(const PointContactShape& s, const Transform& placed, const Vec3& centre, const Vec3& half,
               double reach) {
  const Vec3 c = placed * centre;
  const Mat33& r = placed.R().asMat33();
  Vec3 e;
  for (int i = 0; i < 3; ++i)
    e[i] = std::abs(r(i, 0)) * half[0] + std::abs(r(i, 1)) * half[1] + std::abs(r(i, 2)) * half[2];
  if (s.kind == PointContactShape::Kind::half_space) return c[2] - e[2] < reach;
  // A cylinder's points in reach lie within the box about it (ρ ≥ |x|, |y|).
  const Vec3 box = s.kind == PointContactShape::Kind::box ? s.half : Vec3(s.half[0], s.half[0], s.half[2]);
  for (int i = 0; i < 3; ++i)
    if (std::abs(c[i]) - e[i] >= box[i] + reach + kTie) return false;
  return true;
}

// Two boxes whose edges cross inside each other, where no point of either lies in the other:
// points sit 2.5 cm apart along an edge, so one edge could sink that far into another before a
// point met it (generated piles on Simbody had cartons 5-9 mm into each other so). Box b is
// centred in its frame, half extents `hb`; box a is at `a_in_b`, half extents `ha`. Found when
// the shallowest separating axis of the two is the cross product of an edge of each, shallower
// than any face's by kFaceFirst, and the edges' nearest points lie within both edges.
struct EdgeCrossing {
  bool found = false;
  double depth = 0;  // [m] overlap along the axis
  Vec3 at{0};        // midway between the edges' nearest points, in b's frame
  Vec3 normal{0};    // the axis, out of b towards a, in b's frame
};

// A face contact is the points' (an edge's points lie on the face): a crossing counts only where
// it is shallower than every face's overlap by this [m].
constexpr double kFaceFirst = 1e-4;

EdgeCrossing edge_crossing(const Vec3& hb, const Transform& a_in_b, const Vec3& ha) {
  const Mat33& r = a_in_b.R().asMat33();
  const Vec3& t = a_in_b.p();
  const auto reach = [](const Vec3& half, const Vec3& axis_in_its_frame) {
    return half[0] * std::abs(axis_in_its_frame[0]) + half[1] * std::abs(axis_in_its_frame[1]) +
           half[2] * std::abs(axis_in_its_frame[2]);
  };
  double faces = Infinity;
  for (int k = 0; k < 3; ++k) faces = std::min(faces, hb[k] + reach(ha, ~r.row(k)) - std::abs(t[k]));
  for (int i = 0; i < 3; ++i) faces = std::min(faces, ha[i] + reach(hb, r.col(i)) - std::abs(dot(t, r.col(i))));
  EdgeCrossing best;
  best.depth = faces - kFaceFirst;
  int edge_b = -1, edge_a = -1;
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 3; ++i) {
      Vec3 axis = cross(Vec3(k == 0, k == 1, k == 2), r.col(i));
      const double length = axis.norm();
      if (length < 1e-6) continue;  // parallel edges: a face's axis separates as well
      axis /= length;
      const double overlap = reach(hb, axis) + reach(ha, ~r * axis) - std::abs(dot(t, axis));
      if (overlap < best.depth) {
        best.depth = overlap;
        best.normal = dot(t, axis) >= 0 ? axis : Vec3(-axis);
        edge_b = k;
        edge_a = i;
      }
    }
  if (edge_b < 0) return {};
  // b's edge along axis edge_b, at its corner furthest along the normal; a's along its axis
  // edge_a, at its corner furthest against it.
  Vec3 on_b(0);
  for (int m = 0; m < 3; ++m)
    if (m != edge_b) on_b[m] = best.normal[m] >= 0 ? hb[m] : -hb[m];
  Vec3 on_a = t;
  for (int j = 0; j < 3; ++j)
    if (j != edge_a) on_a -= (dot(best.normal, r.col(j)) >= 0 ? ha[j] : -ha[j]) * r.col(j);
  const Vec3 along_b(edge_b == 0, edge_b == 1, edge_b == 2), along_a = r.col(edge_a);
  const double cosine = dot(along_b, along_a), sine2 = 1 - cosine * cosine;
  const Vec3 w = on_b - on_a;
  const double s = (cosine * dot(along_a, w) - dot(along_b, w)) / sine2;  // along b's edge from on_b
  const double u = (dot(along_a, w) - cosine * dot(along_b, w)) / sine2;  // along a's edge from on_a
  if (std::abs(s) > hb[edge_b] || std::abs(u) > ha[edge_a]) return {};    // past a corner: the points' case
  best.found = true;
  best.at = (on_b + s * along_b + on_a + u * along_a) / 2;
  return best;
}

}  // namespace

void PointContact::realizeTopology(State& state) const {
  anchors_ = forces_.allocateAutoUpdateDiscreteVariable(state, Stage::Dynamics, new Value<Anchors>(), Stage::Velocity);
}

template <typename Apply>
void PointContact::for_each_contact(const State& state, const Apply& apply) const {
  const Anchors& before = Value<Anchors>::downcast(forces_.getDiscreteVariable(state, anchors_));
  Anchors& after = Value<Anchors>::updDowncast(forces_.updDiscreteVarUpdateValue(state, anchors_));
  after.clear();
  std::size_t cursor = 0;  // into `before`: the first anchor whose key is not below the last asked
  const int n = static_cast<int>(bodies_.size());
  // Each body's frame and velocity once per call: looking them up per point cost a third of the time.
  std::vector<Transform> frame(n), shape_frame(n);
  std::vector<SpatialVec> velocity(n);
  for (int i = 0; i < n; ++i) {
    const MobilizedBody& body = matter_.getMobilizedBody(bodies_[i].body);
    frame[i] = body.getBodyTransform(state);
    velocity[i] = body.getBodyVelocity(state);
    shape_frame[i] = frame[i] * bodies_[i].shape.at;
  }
  // The velocity in Ground of the point of body i that is at `world`.
  const auto point_velocity = [&](int i, const Vec3& world) {
    return velocity[i][1] + velocity[i][0] % (world - frame[i].p());
  };
  for (int owner = 0; owner < n; ++owner) {
    const PointContactBody& o = bodies_[owner];
    if (o.points.empty()) continue;
    for (int shape = 0; shape < n; ++shape) {
      const PointContactBody& s = bodies_[shape];
      if (shape == owner || (o.mass == 0 && s.mass == 0)) continue;
      // Far apart: no point of the owner can reach the shape.
      if (s.radius > 0 && o.radius > 0 &&
          (shape_frame[owner].p() - shape_frame[shape].p()).norm() > o.radius + s.radius + rest_depth_)
        continue;
      if (s.radius == 0 &&
          dot(shape_frame[shape].R().z(), shape_frame[owner].p() - shape_frame[shape].p()) > o.radius + rest_depth_)
        continue;  // a half-space below all of the owner's points
      const bool one_immovable = o.mass == 0 || s.mass == 0;
      const double k = one_immovable ? std::max(o.stiffness, s.stiffness)
                                     : 2 * o.stiffness * s.stiffness / (o.stiffness + s.stiffness);
      const double m = one_immovable ? std::max(o.mass, s.mass) : o.mass * s.mass / (o.mass + s.mass);
      const int support = o.mass > 0 ? o.support_points : s.support_points;
      // A dashpot per point that, over the points a body rests on, damps its bounce critically.
      const double c = 2 * damping_ratio_ * std::sqrt(k * m / support);
      const double kt = tangential_ratio_ * k;
      const double mu = 2 * o.friction * s.friction / (o.friction + s.friction);
      const Vec3 toward = ~shape_frame[shape].R() * (shape_frame[owner].p() - shape_frame[shape].p());
      const Transform owner_in_shape = ~shape_frame[shape] * frame[owner];  // one transform per point
      const std::vector<PointRun>& runs = runs_[owner];
      if (!may_reach(s.shape, owner_in_shape, runs.back().centre, runs.back().half, rest_depth_)) continue;
      // One spring at `world` along `normal` (out of the shape), squeezed by `squeeze`, its
      // friction anchored under `key`: keys come in ascending order (Anchors).
      const auto press = [&](const Vec3& world, const Vec3& normal, double squeeze, std::uint64_t key) {
        const Vec3 on_shape = ~frame[shape] * world;  // the station of the shape's body under the point
        const Vec3 v = point_velocity(owner, world) - point_velocity(shape, world);
        const double vn = dot(v, normal);
        const double fn = k * squeeze - c * vn;
        if (fn <= 0) return;  // separating faster than the spring pushes: no pull
        const Vec3 vt = v - vn * normal;
        while (cursor < before.size() && before[cursor].first < key) ++cursor;
        const bool held = cursor < before.size() && before[cursor].first == key;
        const Vec3 anchor = held ? before[cursor].second : on_shape;
        Vec3 stretch = frame[shape].R() * (on_shape - anchor);
        stretch -= dot(stretch, normal) * normal;
        Vec3 ft = -kt * stretch - c * vt;
        const double limit = mu * fn, magnitude = ft.norm();
        Vec3 tie = anchor;
        if (magnitude > limit) {
          // Sliding: friction at the cone, and the anchor moved so that the spring holds just that.
          ft *= limit / magnitude;
          const Vec3 held_stretch = -(ft + c * vt) / kt;
          tie = on_shape - ~frame[shape].R() * held_stretch;
        }
        after.emplace_back(key, tie);
        apply(owner, shape, world, fn * normal + ft);
      };
      for (std::size_t r = 0; r + 1 < runs.size(); ++r) {
        const PointRun& run = runs[r];
        if (!may_reach(s.shape, owner_in_shape, run.centre, run.half, rest_depth_)) continue;
        for (int p = run.first; p < run.first + run.count; ++p) {
          const Penetration pen = penetration(s.shape, owner_in_shape * o.points[p], toward);
          const double squeeze = pen.depth + rest_depth_;  // the spring starts a rest depth out
          if (squeeze > 0)
            press(frame[owner] * o.points[p], shape_frame[shape].R() * pen.normal, squeeze,
                  anchor_key(owner, p, shape));
        }
      }
      // Two boxes' crossing edges, once per pair: after the owner's points, under the last key.
      if (owner < shape && o.shape.kind == PointContactShape::Kind::box &&
          s.shape.kind == PointContactShape::Kind::box) {
        const EdgeCrossing x = edge_crossing(s.shape.half, ~shape_frame[shape] * shape_frame[owner], o.shape.half);
        if (x.found && x.depth + rest_depth_ > 0)
          press(shape_frame[shape] * x.at, shape_frame[shape].R() * x.normal, x.depth + rest_depth_,
                anchor_key(owner, kEdgeCrossingPoint, shape));
      }
    }
  }
  forces_.markDiscreteVarUpdateValueRealized(state, anchors_);
}

void PointContact::calcForce(const State& state, Vector_<SpatialVec>& body_forces, Vector_<Vec3>&, Vector&) const {
  // Summed per body about its origin, then added once: a force added per point cost a sixth.
  std::vector<SpatialVec> on_body(bodies_.size(), SpatialVec(Vec3(0), Vec3(0)));
  std::vector<Vec3> origin(bodies_.size());
  for (std::size_t i = 0; i < bodies_.size(); ++i)
    origin[i] = matter_.getMobilizedBody(bodies_[i].body).getBodyOriginLocation(state);
  for_each_contact(state, [&](int owner, int shape, const Vec3& world, const Vec3& force) {
    on_body[owner] += SpatialVec((world - origin[owner]) % force, force);
    on_body[shape] -= SpatialVec((world - origin[shape]) % force, force);
  });
  for (std::size_t i = 0; i < bodies_.size(); ++i)
    if (bodies_[i].mass > 0) body_forces[bodies_[i].body] += on_body[i];
}

Vec3 PointContact::net_force_on(const State& state, const std::function<bool(MobilizedBodyIndex)>& held) const {
  Vec3 net(0);
  for_each_contact(state, [&](int owner, int shape, const Vec3&, const Vec3& force) {
    const bool a = held(bodies_[owner].body), b = held(bodies_[shape].body);
    if (a && !b) net += force;
    if (b && !a) net -= force;
  });
  return net;
}

}  // namespace sda
