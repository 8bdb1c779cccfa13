#include "cli/solver_flags.h"

#include <gflags/gflags.h>

#include <algorithm>
#include <cstdio>
#include <deque>
#include <string>

#include "cdsp/solver/option_table.h"

namespace cdsp::program {
namespace {

// One option's flag (or an alias's): its value and default, which gflags
// keeps pointers to for good.
struct OptionFlag {
  const OptionDefinition* option = nullptr;
  std::string name, help;
  double number = 0, number_default = 0;
  google::int32 whole = 0, whole_default = 0;
  bool on = false, on_default = false;
  std::string text, text_default;
};

std::deque<OptionFlag>& Flags() {
  static auto* flags = new std::deque<OptionFlag>;
  return *flags;
}

void Register(const OptionDefinition& o, const std::string& name,
              const std::string& help, const nlohmann::json& value) {
  OptionFlag& f = Flags().emplace_back();
  f.option = &o;
  f.name = name;
  f.help = help;
  const char* file = __FILE__;
  switch (o.kind) {
    case OptionKind::kNumber:
      f.number = f.number_default = value.get<double>();
      google::FlagRegisterer(f.name.c_str(), f.help.c_str(), file, &f.number,
                             &f.number_default);
      break;
    case OptionKind::kWhole:
      f.whole = f.whole_default = value.get<google::int32>();
      google::FlagRegisterer(f.name.c_str(), f.help.c_str(), file, &f.whole,
                             &f.whole_default);
      break;
    case OptionKind::kSwitch:
      f.on = f.on_default = value.get<bool>();
      google::FlagRegisterer(f.name.c_str(), f.help.c_str(), file, &f.on,
                             &f.on_default);
      break;
    case OptionKind::kChoice:
      f.text = f.text_default = value.get<std::string>();
      google::FlagRegisterer(f.name.c_str(), f.help.c_str(), file, &f.text,
                             &f.text_default);
      break;
  }
}

// Every option of the table as a flag of its name, and of each alias.
const bool kRegistered = [] {
  const ReconstructionOptions defaults;
  for (const OptionDefinition& o : OptionDefinitions()) {
    const nlohmann::json value = o.get(defaults);
    Register(o, o.name, o.help + " Accepts " + o.accepted + ".", value);
    for (const std::string& alias : o.aliases)
      Register(o, alias, "The earlier name of --" + o.name + ".", value);
  }
  return true;
}();

nlohmann::json FlagValue(const OptionFlag& f) {
  switch (f.option->kind) {
    case OptionKind::kNumber:
      return f.number;
    case OptionKind::kWhole:
      return f.whole;
    case OptionKind::kSwitch:
      return f.on;
    case OptionKind::kChoice:
      break;
  }
  return f.text;
}

}  // namespace
}  // namespace cdsp::program

DEFINE_bool(verbose, false, "Print every Levenberg-Marquardt iteration.");

namespace cdsp::program {

ReconstructionOptions SolverOptionsFromFlags() {
  ReconstructionOptions options;
  // Each option's own flag, then an alias registered after it, where that
  // was given or had its default changed (SetCommandLineOptionWithMode).
  const ReconstructionOptions defaults;
  for (const OptionFlag& f : Flags()) {
    if (f.name != f.option->name &&
        google::GetCommandLineFlagInfoOrDie(f.name.c_str()).is_default &&
        FlagValue(f) == f.option->get(defaults))
      continue;
    f.option->set(options,
                  CheckedValue(*f.option, FlagValue(f), "--" + f.name));
  }
  return options;
}

void PrintProgress(const ProgressEvent& e) {
  if (e.levels > 1 && (e.outer || FLAGS_verbose))
    std::printf("level %d/%d (%d vertices) ", e.level + 1, e.levels,
                e.level_vertices);
  if (e.outer) {
    std::printf("outer %d: sigma %.4f, cost %.6g, %.1f s",
                e.outer_iteration + 1, e.sigma, e.cost, e.seconds);
    if (e.seconds_left >= 0) std::printf(", about %.0f s left", e.seconds_left);
    std::printf("\n");
  } else if (FLAGS_verbose) {
    std::printf("  lm %d: cost %.6g, step %.3g, %.1f s\n", e.lm_iteration,
                e.cost, e.step_norm, e.seconds);
  }
  std::fflush(stdout);
}

}  // namespace cdsp::program
