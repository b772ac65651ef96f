#include "common/search/engine_kind.h"

namespace sda {

std::string_view to_string(EngineKind engine) {
  switch (engine) {
    case EngineKind::simbody:
      return "simbody";
    case EngineKind::mujoco:
      return "mujoco";
  }
  return "?";
}

std::optional<EngineKind> parse_engine_kind(std::string_view name) {
  for (EngineKind e : kAllEngineKinds)
    if (to_string(e) == name) return e;
  return std::nullopt;
}

}  // namespace sda
