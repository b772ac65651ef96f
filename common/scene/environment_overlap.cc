#include "common/scene/environment_overlap.h"

#include <algorithm>
#include <cmath>

namespace sda {

EnvironmentOverlap::EnvironmentOverlap(const std::vector<EnvironmentPart>& environment) : parts_(&environment) {
  for (const auto& part : environment) {
    std::vector<ConvexPolytope> pieces;
    std::vector<Eigen::Vector3d> outward;
    if (const auto* box = std::get_if<BoxShape>(&part.geometry)) {
      pieces.push_back(convex_polytope(transformed(hull_points(*box), part.pose)));
    } else if (const auto* mesh = std::get_if<MeshShape>(&part.geometry)) {
      const std::vector<Eigen::Vector3d> v = transformed(mesh->mesh.vertices, part.pose);
      for (const auto& t : mesh->mesh.triangles) {
        pieces.push_back(triangle_polytope(v[t[0]], v[t[1]], v[t[2]]));
        outward.push_back((v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]).normalized());
      }
    }
    pieces_.push_back(std::move(pieces));
    outward_.push_back(std::move(outward));
  }
}

double EnvironmentOverlap::depth(const ConvexPolytope& body, std::size_t part) const {
  double deepest = -INFINITY;
  if (const auto* plane = std::get_if<PlaneShape>(&(*parts_)[part].geometry)) {
    for (const auto& v : body.vertices) deepest = std::max(deepest, plane->offset - plane->normal.dot(v));
    return deepest;
  }
  for (const auto& piece : pieces_[part])
    if (piece.bounds.intersects(body.bounds)) deepest = std::max(deepest, penetration_depth(body, piece));
  return deepest;
}

double EnvironmentOverlap::clearance(const ConvexPolytope& body) const {
  double least = INFINITY;
  for (std::size_t part = 0; part < pieces_.size(); ++part) {
    if (const auto* plane = std::get_if<PlaneShape>(&(*parts_)[part].geometry)) {
      for (const auto& v : body.vertices) least = std::min(least, plane->normal.dot(v) - plane->offset);
      continue;
    }
    for (const auto& piece : pieces_[part]) {
      // Boxes apart are at least their bounds' gap apart; the full test only where they are close.
      const double gap = std::max(0.0, bounds_gap(piece.bounds, body.bounds));
      least = std::min(least, gap > least ? gap : separation(body, piece));
    }
  }
  return least;
}

Eigen::Vector3d EnvironmentOverlap::push_out(ConvexPolytope body, double kept) const {
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  auto move = [&](const Eigen::Vector3d& t) {
    translate(body, t);
    total += t;
  };
  auto lowest_along = [&](const Eigen::Vector3d& n) {
    double lowest = INFINITY;
    for (const auto& v : body.vertices) lowest = std::min(lowest, n.dot(v));
    return lowest;
  };
  for (std::size_t part = 0; part < pieces_.size(); ++part) {
    if (const auto* plane = std::get_if<PlaneShape>(&(*parts_)[part].geometry)) {
      const double depth = plane->offset - lowest_along(plane->normal);
      if (depth > kept) move((depth - kept) * plane->normal);
      continue;
    }
    for (std::size_t k = 0; k < pieces_[part].size(); ++k) {
      const ConvexPolytope& piece = pieces_[part][k];
      if (!piece.bounds.intersects(body.bounds)) continue;
      const Penetration p = penetration(piece, body);
      if (p.depth <= kept) continue;
      if (outward_[part].empty()) {
        move((p.depth - kept) * p.axis);
      } else {
        const Eigen::Vector3d& n = outward_[part][k];
        const double depth = n.dot(piece.vertices[0]) - lowest_along(n);
        if (depth > kept) move((depth - kept) * n);
      }
    }
  }
  return total;
}

EnvironmentContact EnvironmentOverlap::deepest(const ConvexPolytope& body) const {
  EnvironmentContact contact;
  contact.depth = -INFINITY;
  for (std::size_t i = 0; i < pieces_.size(); ++i) {
    const double d = depth(body, i);
    if (d > contact.depth) contact = {d, static_cast<int>(i)};
  }
  return contact;
}

}  // namespace sda
