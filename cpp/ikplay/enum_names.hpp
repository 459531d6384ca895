// The one way enums are named: a table of (value, name) pairs next to the enum, read both ways by these functions.
#pragma once

#include <optional>
#include <string>
#include <utility>

namespace ikplay {

template <typename Enum, size_t N>
const char* enumName(const std::pair<Enum, const char*> (&names)[N], Enum value) {
  for (const auto& entry : names) {
    if (entry.first == value) return entry.second;
  }
  return "unknown";
}

template <typename Enum, size_t N>
std::optional<Enum> enumFromName(const std::pair<Enum, const char*> (&names)[N], const std::string& name) {
  for (const auto& entry : names) {
    if (name == entry.second) return entry.first;
  }
  return std::nullopt;
}

// "a, b, c" for messages.
template <typename Enum, size_t N>
std::string enumNames(const std::pair<Enum, const char*> (&names)[N]) {
  std::string list;
  for (const auto& entry : names) list += (list.empty() ? "" : ", ") + std::string(entry.second);
  return list;
}

}  // namespace ikplay
