#include "common/search/engine_kind.h"

#include "common/util/enum_names.h"

namespace sda {
namespace {

constexpr EnumNames<EngineKind, 2> kNames{{{EngineKind::simbody, "simbody"}, {EngineKind::mujoco, "mujoco"}}};
constexpr EnumNames<EngineChoice, 3> kChoiceNames{
    {{EngineChoice::simbody, "simbody"}, {EngineChoice::mujoco, "mujoco"}, {EngineChoice::both, "both"}}};

}  // namespace

std::string_view to_string(EngineKind engine) { return name_of(kNames, engine); }

std::optional<EngineKind> parse_engine_kind(std::string_view name) { return parse_name(kNames, name); }

std::string_view to_string(EngineChoice choice) { return name_of(kChoiceNames, choice); }

std::optional<EngineChoice> parse_engine_choice(std::string_view name) { return parse_name(kChoiceNames, name); }

EngineChoice engine_choice_of(EngineKind engine) {
  return engine == EngineKind::mujoco ? EngineChoice::mujoco : EngineChoice::simbody;
}

EngineKind jobs_engine(EngineChoice choice) {
  return choice == EngineChoice::mujoco ? EngineKind::mujoco : EngineKind::simbody;
}

}  // namespace sda
