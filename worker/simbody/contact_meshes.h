// Contact meshes for Simbody's elastic foundation. Its springs sit at face centroids, so the
// faces decide where a body is supported, and their number is what each contact costs.
// Internal to worker/.
#pragma once

#include "Simbody.h"

namespace sda {

// A brick mesh with faces of about `face` metres (Simbody's own resolution rule).
SimTK::PolygonalMesh brick_mesh(const SimTK::Vec3& half, double face);

// A closed can along z: a `sides`-gon prism of `segments` rings of side quads; each cap is a fan
// to a ring at 0.8 r and a ring of quads out to the rim. The rim ring keeps the centroids that
// carry a standing can at 0.87–0.93 r, so it tips close to where a real can does; the tube
// needs no finer rings than `segments`.
SimTK::PolygonalMesh can_mesh(double radius, double half_length, int sides, int segments);

}  // namespace sda
