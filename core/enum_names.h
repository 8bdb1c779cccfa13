#ifndef CDSP_CORE_ENUM_NAMES_H_
#define CDSP_CORE_ENUM_NAMES_H_

// One name table per enum that users type (a flag, a spec key, a Python
// keyword): each enum's header specialises EnumNames<Enum> with its table,
// and every program, file format and binding names and parses it here.
//
//   template <> struct EnumNames<MetricTerm> {
//     static constexpr std::pair<MetricTerm, const char*> kTable[] = {
//         {MetricTerm::kConformal, "conformal"}, ...};
//   };

#include <string>
#include <utility>

#include "cdsp/core/errors.h"

namespace cdsp {

template <typename Enum>
struct EnumNames;

/// The name of `value` ("" for a value outside the table).
template <typename Enum>
const char* NameOf(Enum value) {
  for (const auto& [entry, name] : EnumNames<Enum>::kTable)
    if (entry == value) return name;
  return "";
}

/// "a, b or c": the names, for help texts and messages.
template <typename Enum>
std::string NameChoices() {
  std::string text;
  const std::size_t count = std::size(EnumNames<Enum>::kTable);
  for (std::size_t i = 0; i < count; ++i) {
    if (i > 0) text += i + 1 == count ? " or " : ", ";
    text += EnumNames<Enum>::kTable[i].second;
  }
  return text;
}

/// The value named `text`. Throws InvalidInputError "WHAT must be a, b or
/// c, not 'text'" for any other text.
template <typename Enum>
Enum ParseName(const std::string& text, const std::string& what) {
  for (const auto& [entry, name] : EnumNames<Enum>::kTable)
    if (text == name) return entry;
  throw InvalidInputError(what + " must be " + NameChoices<Enum>() + ", not '" +
                          text + "'");
}

}  // namespace cdsp

#endif  // CDSP_CORE_ENUM_NAMES_H_
