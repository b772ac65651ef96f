// Objects of realistic sizes and masses for generated piles: logistics cartons and supermarket
// products (docs/benchmark.md#generated-piles lists the catalogue and where it comes from).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "common/scene/scene.h"
#include "common/search/seeded_random.h"

namespace sda {

enum class Product { carton, can, box };

std::string_view to_string(Product product);
std::optional<Product> parse_product(std::string_view name);  // "cartons", "cans", "boxes" (or singular)

// One object of the kind, its size and mass drawn from the catalogue; its pose is left at the origin.
SceneObject draw_product(Product product, SeededRandom& random, const std::string& name);

}  // namespace sda
