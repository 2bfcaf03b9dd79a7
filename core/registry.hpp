// A registry of named variants (dispatch policies, matchers): a constant table of {name, summary,
// factory}; lookups, "expected one of" messages and help texts all come from it.
//   const auto* entry = core::findEntry(dispatchPolicies(), "window");   // nullptr if unknown
//   core::alternatives(dispatchPolicies()) == "critical-path, sequential or window"
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>

namespace trussmorph::core {

template <class Factory>
struct RegistryEntry {
  std::string_view name;     // as typed on the command line and written to CSV and JSON
  std::string_view summary;  // one phrase for help texts, lower case, no final period
  Factory make;
};

// The entry called `name`, or nullptr.
template <class Factory>
const RegistryEntry<Factory>* findEntry(std::span<const RegistryEntry<Factory>> entries, std::string_view name) {
  for (const RegistryEntry<Factory>& entry : entries) {
    if (entry.name == name) return &entry;
  }
  return nullptr;
}

// The names joined by `separator`: "sequential|parallel", "sequential, parallel".
template <class Factory>
std::string joinedNames(std::span<const RegistryEntry<Factory>> entries, std::string_view separator) {
  std::string text;
  for (const RegistryEntry<Factory>& entry : entries) {
    if (!text.empty()) text += separator;
    text += entry.name;
  }
  return text;
}

// Each entry's text(entry), listed as "a", "a or b", "a, b or c".
template <class Factory, class Text>
std::string listed(std::span<const RegistryEntry<Factory>> entries, Text&& text) {
  std::string list;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (i > 0) list += i + 1 == entries.size() ? " or " : ", ";
    list += text(entries[i]);
  }
  return list;
}

// "sequential or parallel" — for "expected …" messages.
template <class Factory>
std::string alternatives(std::span<const RegistryEntry<Factory>> entries) {
  return listed(entries, [](const RegistryEntry<Factory>& e) { return std::string(e.name); });
}

// "sequential (summary) or parallel (summary)" — for option descriptions.
template <class Factory>
std::string described(std::span<const RegistryEntry<Factory>> entries) {
  return listed(entries, [](const RegistryEntry<Factory>& e) {
    return std::string(e.name) + " (" + std::string(e.summary) + ")";
  });
}

}  // namespace trussmorph::core
