// EnumNames: the text name of every enumerator of a configuration enum, for files and messages.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace marsupial {

/// Specialise for each configuration enum with `static constexpr std::array<std::pair<E,
/// std::string_view>, N> kNames`; the files read and write enumerators by these names.
template <class E>
struct EnumNames;

/// True for enums that have an EnumNames specialisation.
template <class E>
concept NamedEnum = std::is_enum_v<E> && requires {
  EnumNames<E>::kNames;
};

/// The name of `value` (empty when `value` is not a listed enumerator).
template <NamedEnum E>
constexpr std::string_view EnumName(E value) {
  for (const auto& [enumerator, name] : EnumNames<E>::kNames) {
    if (enumerator == value) return name;
  }
  return {};
}

/// The enumerator called `name`, or nothing.
template <NamedEnum E>
constexpr std::optional<E> EnumFromName(std::string_view name) {
  for (const auto& [enumerator, enumerator_name] : EnumNames<E>::kNames) {
    if (enumerator_name == name) return enumerator;
  }
  return std::nullopt;
}

/// "one of a, b, c": the rule quoted when a name is not recognised.
template <NamedEnum E>
std::string EnumRule() {
  std::string rule = "must be one of";
  const char* separator = " ";
  for (const auto& entry : EnumNames<E>::kNames) {
    rule += separator;
    rule += entry.second;
    separator = ", ";
  }
  return rule;
}

}  // namespace marsupial
