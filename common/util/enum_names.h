// One table of names per enum, read both ways, so that an enum's to_string and parse are the
// same list written once: `constexpr EnumNames<Color, 2> kColorNames{{{Color::red, "red"}, …}};`
// then name_of(kColorNames, c) and parse_name(kColorNames, "red"). A value missing from its table
// reads "?" (tests round-trip every enumerator).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>
#include <utility>

namespace sda {

template <class Enum, std::size_t N>
using EnumNames = std::array<std::pair<Enum, std::string_view>, N>;

template <class Enum, std::size_t N>
constexpr std::string_view name_of(const EnumNames<Enum, N>& names, Enum value) {
  for (const auto& [e, name] : names)
    if (e == value) return name;
  return "?";
}

template <class Enum, std::size_t N>
constexpr std::optional<Enum> parse_name(const EnumNames<Enum, N>& names, std::string_view name) {
  for (const auto& [e, n] : names)
    if (n == name) return e;
  return std::nullopt;
}

}  // namespace sda
