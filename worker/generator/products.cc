#include "worker/generator/products.h"

#include <algorithm>
#include <array>

#include "common/util/enum_names.h"

namespace sda {
namespace {

constexpr EnumNames<Product, 3> kProductNames{
    {{Product::carton, "carton"}, {Product::can, "can"}, {Product::box, "box"}}};
constexpr EnumNames<Product, 3> kProductPlurals{
    {{Product::carton, "cartons"}, {Product::can, "cans"}, {Product::box, "boxes"}}};

// Outer sizes of common shipping cartons (FEFCO 0201 stock sizes, metres).
constexpr std::array<std::array<double, 3>, 6> kCartons{{
    {0.30, 0.20, 0.15},
    {0.40, 0.30, 0.25},
    {0.40, 0.40, 0.45},
    {0.50, 0.35, 0.30},
    {0.60, 0.40, 0.40},
    {0.30, 0.30, 0.30},
}};
// Cans: radius, height, full mass (330 ml drink, 400 g food tin, 850 g tin).
constexpr std::array<std::array<double, 3>, 3> kCans{{{0.033, 0.115, 0.35}, {0.0375, 0.11, 0.45}, {0.05, 0.12, 0.9}}};
// Packaged products: depth, width, height, mass (cereal, pasta, tea, detergent).
constexpr std::array<std::array<double, 4>, 4> kBoxes{{
    {0.07, 0.19, 0.28, 0.5},
    {0.05, 0.12, 0.20, 0.5},
    {0.08, 0.08, 0.14, 0.1},
    {0.10, 0.20, 0.25, 1.5},
}};

double jitter(SeededRandom& random, double value, double fraction) {
  return value * (1 + fraction * (2 * random.uniform() - 1));
}

template <class Table>
const auto& pick(const Table& table, SeededRandom& random) {
  return table[std::min(table.size() - 1, static_cast<std::size_t>(random.uniform() * table.size()))];
}

}  // namespace

std::string_view to_string(Product product) { return name_of(kProductNames, product); }

std::optional<Product> parse_product(std::string_view name) {
  if (const auto p = parse_name(kProductNames, name)) return p;
  return parse_name(kProductPlurals, name);  // --mix cartons,cans
}

SceneObject draw_product(Product product, SeededRandom& random, const std::string& name) {
  SceneObject o;
  o.name = name;
  switch (product) {
    case Product::carton: {
      const auto& size = pick(kCartons, random);
      const Eigen::Vector3d s(jitter(random, size[0], 0.1), jitter(random, size[1], 0.1), jitter(random, size[2], 0.1));
      o.shape = BoxShape{s};
      // Packed goods: 80–220 kg/m³; at most 15 kg, so that the gripper's 250 N limit lifts it.
      o.mass = std::clamp(s.prod() * (80 + 140 * random.uniform()), 0.5, 15.0);
      o.friction = 0.6;  // cardboard on cardboard or steel
      break;
    }
    case Product::can: {
      const auto& can = pick(kCans, random);
      o.shape = CylinderShape{can[0], can[1]};
      o.mass = jitter(random, can[2], 0.05);
      o.friction = 0.4;  // tinplate on a coated shelf board
      break;
    }
    case Product::box: {
      const auto& box = pick(kBoxes, random);
      o.shape = BoxShape{
          Eigen::Vector3d(jitter(random, box[0], 0.05), jitter(random, box[1], 0.05), jitter(random, box[2], 0.05))};
      o.mass = jitter(random, box[3], 0.1);
      o.friction = 0.5;  // printed carton board
      break;
    }
  }
  return o;
}

}  // namespace sda
