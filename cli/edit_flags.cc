#include "cli/edit_flags.h"

#include <gflags/gflags.h>

#include <cmath>
#include <deque>
#include <limits>
#include <map>

#include "cdsp/core/errors.h"

namespace cdsp::program {
namespace {

// A flag's value and default; gflags keeps pointers to both for good.
struct FlagStorage {
  double value, default_value;
  google::int32 count, default_count;
};

std::map<std::string, FlagStorage*>& Storage() {
  static auto* storage = new std::map<std::string, FlagStorage*>;
  return *storage;
}

// The edits that take `parameter`, as "bilateral, laplacian".
std::string UsedBy(const std::string& parameter) {
  std::string names;
  for (const EditDefinition& edit : EditDefinitions())
    for (const std::string& name : edit.parameters)
      if (name == parameter) names += (names.empty() ? "" : ", ") + edit.name;
  return names;
}

}  // namespace

bool RegisterEditFlags(const char* file) {
  static auto* help = new std::deque<std::string>;
  for (const EditParameter& p : EditParameters()) {
    auto* storage = new FlagStorage{p.default_value, p.default_value, 0, 0};
    Storage()[p.name] = storage;
    help->push_back(UsedBy(p.name) + ": " + p.help + ".");
    if (p.kind == EditValueKind::kCount) {
      storage->count = storage->default_count =
          static_cast<google::int32>(p.default_value);
      google::FlagRegisterer(p.name.c_str(), help->back().c_str(), file,
                             &storage->count, &storage->default_count);
    } else {
      google::FlagRegisterer(p.name.c_str(), help->back().c_str(), file,
                             &storage->value, &storage->default_value);
    }
  }
  return true;
}

const char* EditFlagHelp() {
  static const std::string help = [] {
    std::string text = "The edit:";
    for (const EditDefinition& edit : EditDefinitions())
      text += " " + edit.name + (&edit == &EditDefinitions().back() ? "" : ",");
    return text + " (docs/curvature.md lists their parameters).";
  }();
  return help.c_str();
}

double EditFlagValue(const std::string& name) {
  const FlagStorage* storage = Storage().at(name);
  return FindEditParameter(name)->kind == EditValueKind::kCount
             ? storage->count
             : storage->value;
}

EditRequest EditFromFlags(const std::string& name, const std::string& which) {
  EditRequest request;
  request.name = name;
  request.which = ParseName<Which>(which, "--which");
  for (const EditParameter& p : EditParameters())
    if (!google::GetCommandLineFlagInfoOrDie(p.name.c_str()).is_default)
      request.values[p.name] = EditFlagValue(p.name);
  return request;
}

}  // namespace cdsp::program
