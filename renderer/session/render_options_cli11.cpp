// Stage: session, the command-line edge. See render_options_cli11.h.
#include "renderer/session/render_options_cli11.h"

namespace zbuf {
namespace {

CLI::Option* add(CLI::App& app, const RenderOptionSpec& spec, std::function<void(const std::string&)> set) {
  CLI::Option* option;
  if (spec.repeatable) {
    option = app.add_option_function<std::vector<std::string>>(
        spec.name,
        [set](const std::vector<std::string>& values) {
          for (const std::string& v : values) set(v);
        },
        spec.help);
    option->allow_extra_args(false);
  } else {
    option = app.add_option_function<std::string>(spec.name, std::move(set), spec.help);
  }
  option->type_name(spec.valueName);
  if (!spec.defaultText.empty()) option->default_str(spec.defaultText);
  return option;
}

}  // namespace

void addRenderOptions(CLI::App& app, RenderOptions& options, bool sceneRequired) {
  for (const RenderOptionSpec& spec : renderOptionSpecs()) {
    CLI::Option* option = add(app, spec, [&options, &spec](const std::string& v) { spec.set(options, v); });
    if (spec.name == "SCENE") option->required(sceneRequired);
  }
}

void addLimitOptions(CLI::App& app, LimitOptions& limits) {
  for (const RenderOptionSpec& spec : renderOptionSpecs()) {
    if (!spec.limit) continue;
    add(app, spec, [&limits, &spec](const std::string& v) {
      RenderOptions o;
      o.limits = limits;
      spec.set(o, v);
      limits = o.limits;
    });
  }
}

}  // namespace zbuf
