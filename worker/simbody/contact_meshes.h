// Contact meshes for Simbody's elastic foundation. Its springs sit at face centroids, so the
// faces decide where a body is supported, and their number is what each contact costs.
// Internal to worker/.
#pragma once

#include "Simbody.h"

namespace sda {

// A brick mesh with faces of about `face` metres (Simbody's own resolution rule).
SimTK::PolygonalMesh brick_mesh(const SimTK::Vec3& half, double face);

// A closed can along z: a `sides`-gon prism of `segments` rings of side quads; each cap is a fan
// to a ring at `rim_ring` · r and a ring of quads out to the rim. The rim ring puts centroids
// that carry a tilted can near its rim (at 0.8: 0.87–0.93 r); the tube needs no finer rings
// than `segments`.
SimTK::PolygonalMesh can_mesh(double radius, double half_length, int sides, int segments, double rim_ring);

}  // namespace sda
