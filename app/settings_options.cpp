#include "settings_options.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <type_traits>
#include <variant>

#include "quote.hpp"

namespace lightlab {

namespace {

// Parses "A,B,C[,D]" into exactly `n` (or `n - 1` when the last is optional) finite numbers.
template <int N>
bool parseNumbers(const std::string& text, glm::vec<N, float>& out, bool lastOptional = false) {
  std::stringstream in(text);
  std::string item;
  int count = 0;
  glm::vec<N, float> v = out;
  while (std::getline(in, item, ',')) {
    if (count == N) return false;
    // strtof, not stof: stof refuses subnormals (1e-40, ERANGE), which are finite floats.
    char* end = nullptr;
    const float f = std::strtof(item.c_str(), &end);
    if (item.empty() || end != item.c_str() + item.size() || !std::isfinite(f)) return false;
    v[count++] = f;
  }
  if (count != N && !(lastOptional && count == N - 1)) return false;
  out = v;
  return true;
}

// A CLI11 option that fills a glm vector from "X,Y,Z" (or "R,G,B[,A]" with the last optional).
template <int N>
CLI::Option* addVector(CLI::App& app, const std::string& name, glm::vec<N, float>& target,
                       const std::string& help, bool lastOptional = false) {
  return app.add_option_function<std::string>(
      name,
      [&target, name, lastOptional](const std::string& text) {
        if (!parseNumbers<N>(text, target, lastOptional))
          throw CLI::ValidationError(name, "expected " + std::to_string(N) + " comma-separated numbers");
      },
      help);
}

// A setting's help: the row's text, its range and its default (from Settings{}, or the row's note).
std::string helpFor(const SettingField& f) {
  std::string help = f.help;
  auto num = [](double v) { return shortestText(float(v)); };
  if (f.check == Check::Between) help += ", " + num(f.min) + "-" + num(f.max);
  if (f.check == Check::Open)
    help += ", between " + num(f.min) + " and " + num(f.max) + (*f.unit ? std::string(" ") + f.unit : "");
  const bool isFlag = std::holds_alternative<FieldRef<bool>>(f.value);
  const std::string shown = f.defaultNote ? f.defaultNote : isFlag ? "" : fieldText(f, Settings{});
  if (!shown.empty()) help += " (default " + shown + ")";
  return help;
}

}  // namespace

std::vector<std::pair<const SettingField*, CLI::Option*>> addSettingOptions(CLI::App& app, Settings& cli) {
  std::vector<std::pair<const SettingField*, CLI::Option*>> options;
  for (const SettingField& f : settingsSchema()) {
    if (!f.flag) continue;
    const std::string flag = f.flag, help = helpFor(f);
    CLI::Option* o = std::visit(
        [&](const auto& ref) -> CLI::Option* {
          using R = std::decay_t<decltype(ref)>;
          if constexpr (std::is_same_v<R, FieldRef<bool>>) {
            return app.add_flag(flag, ref(cli), help);
          } else if constexpr (std::is_same_v<R, FieldRef<int>> || std::is_same_v<R, FieldRef<float>>) {
            return app.add_option(flag, ref(cli), help);
          } else if constexpr (std::is_same_v<R, FieldRef<glm::vec3>>) {
            return addVector<3>(app, flag, ref(cli), help)->type_name(f.typeName);
          } else if constexpr (std::is_same_v<R, FieldRef<glm::vec4>>) {
            return addVector<4>(app, flag, ref(cli), help, true)->type_name(f.typeName);
          } else {
            return app
                .add_option_function<std::string>(
                    flag,
                    [ref, flag, &cli](const std::string& text) {
                      if (!ref.set(cli, text))
                        throw CLI::ValidationError(flag, "unknown value '" + text + "'");
                    },
                    help)
                ->type_name("NAME");
          }
        },
        f.value);
    options.emplace_back(&f, o);
  }
  return options;
}

}  // namespace lightlab
