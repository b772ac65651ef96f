// The worker benchmarks' container: a half-unloaded container of N objects, as YAML.
#pragma once

#include <sstream>
#include <string>

namespace sda {

// Two-high stacks of 0.4 × 0.3 × 0.3 m cartons against the back wall, and every third object a
// can (r 4 cm, 12 cm) on the floor in front of them, as in a half-unloaded container. N = 6 is
// the notes' scene: 4 cartons, 2 cans.
inline std::string container_scene(int n) {
  const int cans = n / 3, cartons = n - cans;
  const int columns = (cartons + 1) / 2;
  std::ostringstream y;
  y << "name: container-" << n << "\nenvironment:\n"
    << "  - {name: floor, plane: {normal: [0, 0, 1], offset: 0}}\n"
    << "  - {name: back_wall, plane: {normal: [-1, 0, 0], offset: -0.85}}\n"
    << "workspace: {min: [-0.3, -1.5, -0.02], max: [0.9, 1.5, 1.5]}\naccess: {direction: [-1, 0, 0]}\nobjects:\n";
  for (int i = 0; i < cartons; ++i) {
    const double col = i / 2 - (columns - 1) / 2.0;
    y << "  - {name: carton" << i << ", box: {size: [0.4, 0.3, 0.3]}, mass: 3, pose: {xyz: [0.6, " << col * 0.32 << ", "
      << 0.15 + 0.3 * (i % 2) << "]}}\n";
  }
  for (int i = 0; i < cans; ++i)
    y << "  - {name: can" << i << ", cylinder: {radius: 0.04, length: 0.12}, mass: 0.4, pose: {xyz: [0.3, "
      << (i - (cans - 1) / 2.0) * 0.2 + 0.1 << ", 0.06]}}\n";
  return y.str();
}

}  // namespace sda
