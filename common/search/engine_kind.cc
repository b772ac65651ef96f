#include "common/search/engine_kind.h"

#include "common/util/enum_names.h"

namespace sda {
namespace {

constexpr EnumNames<EngineKind, 2> kNames{{{EngineKind::simbody, "simbody"}, {EngineKind::mujoco, "mujoco"}}};

}  // namespace

std::string_view to_string(EngineKind engine) { return name_of(kNames, engine); }

std::optional<EngineKind> parse_engine_kind(std::string_view name) { return parse_name(kNames, name); }

}  // namespace sda
