// Scenes the locality and independent-pile tests share.
#pragma once

#include <string>

#include "common/scene/scene_loader.h"

namespace sda {

inline Scene scene_text(const std::string& yaml) { return parse_scene(yaml, "inline.yaml", SDA_TEST_DATA_DIR); }

// Two stacks of two cartons 1 m apart in a wide container: removing from one cannot reach the other.
inline Scene two_stacks() { return load_scene(std::string(SDA_TEST_DATA_DIR) + "/two_stacks.yaml"); }

// A 0.5 m panel leaning at 15° on a box's top edge (its foot at y 0.24), and a 10 cm cube at
// cube_x, cube_y.
inline Scene panel_and_cube(double cube_x, double cube_y) {
  return scene_text(R"(name: travelling
environment:
  - {name: floor, plane: {normal: [0, 0, 1], offset: 0}}
  - {name: back_wall, plane: {normal: [-1, 0, 0], offset: -1.0}}
workspace: {min: [-0.6, -0.8, -0.02], max: [1.05, 0.8, 1.5]}
access: {direction: [-1, 0, 0]}
objects:
  - {name: box, box: {size: [0.4, 0.3, 0.3]}, mass: 4, pose: {xyz: [0.6, 0, 0.15]}}
  - {name: panel, box: {size: [0.3, 0.02, 0.5]}, mass: 1, pose: {xyz: [0.6, 0.1754, 0.2441], rpy_deg: [15, 0, 0]}}
  - {name: cube, box: {size: [0.1, 0.1, 0.1]}, mass: 0.5, pose: {xyz: [)" +
                    std::to_string(cube_x) + ", " + std::to_string(cube_y) + R"(, 0.05]}}
)");
}

// The cube in front of the panel, beside the gripper's corridor to the box: a place for the
// search tests' doubles to move the panel to.
inline Scene panel_dragged_past_a_cube(double cube_y) { return panel_and_cube(0.1, cube_y); }

// The cube beside the box on its far side from the panel (x 0.55-0.65, y below cube_y + 0.05).
// Pulled out, the box leaves the panel without support: friction at its edge (about 0.6 · 1.3 N)
// cannot drag the panel's foot (0.6 · 9.8 N on the floor), so it falls flat across the box's
// place, its top edge ending at y −0.29 (measured), against the cube.
inline Scene panel_falls_onto_a_cube(double cube_y) { return panel_and_cube(0.6, cube_y); }

}  // namespace sda
