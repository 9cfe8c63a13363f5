#include "gui/parameter_adapter.h"

#include "backend/core/config/config_sources.h"
#include "gui/qt_text.h"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>

namespace attendant::gui {
namespace {

widgets::ParameterInfo::Type infoType(ParamType type) {
  switch (type) {
    case ParamType::kBool:
      return widgets::ParameterInfo::Type::kBool;
    case ParamType::kInt:
      return widgets::ParameterInfo::Type::kInt;
    case ParamType::kDouble:
      return widgets::ParameterInfo::Type::kDouble;
    case ParamType::kString:
      return widgets::ParameterInfo::Type::kString;
    case ParamType::kEnum:
      return widgets::ParameterInfo::Type::kEnum;
  }
  return widgets::ParameterInfo::Type::kString;
}

}  // namespace

QVector<widgets::ParameterInfo> parameterInfos(const Config& config) {
  QVector<widgets::ParameterInfo> infos;
  for (const ParamSpec& spec : config.schema().specs()) {
    widgets::ParameterInfo info;
    info.key = qs(spec.key);
    info.type = infoType(spec.type);
    info.unit = qs(spec.unit);
    info.doc = qs(spec.doc);
    info.default_text = qs(formatParamValue(spec.default_value));
    info.value_text = valueText(config, spec.key);
    info.min = spec.min;
    info.max = spec.max;
    for (const auto& choice : spec.choices) info.choices.append(qs(choice));
    info.live = spec.live;
    infos.append(info);
  }
  return infos;
}

QString valueText(const Config& config, const std::string& key) {
  return qs(formatParamValue(config.get(key)));
}

Status saveProfile(const Config& config, const std::string& path) {
  const auto overrides = config.overrides();
  const YAML::Node root = nestedYaml({overrides.begin(), overrides.end()});
  std::ofstream out(path);
  if (!out) return invalidArgument("profile '" + path + "' cannot be written");
  out << "# Attendant parameter profile: values that differ from the defaults.\n";
  if (root.size() > 0) {
    YAML::Emitter emitter;
    emitter << root;
    out << emitter.c_str() << "\n";
  } else {
    out << "{}\n";
  }
  return out ? Status::ok() : invalidArgument("profile '" + path + "' could not be written");
}

Result<Config> loadProfile(const std::string& path) {
  Config profile;
  Status status = profile.loadFile(path);
  if (!status.isOk()) return status;
  return profile;
}

std::vector<std::pair<std::string, std::string>> differences(const Config& current,
                                                             const Config& target) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const ParamSpec& spec : target.schema().specs()) {
    const ParamValue& wanted = target.get(spec.key);
    if (!(current.get(spec.key) == wanted)) out.emplace_back(spec.key, formatParamValue(wanted));
  }
  return out;
}

}  // namespace attendant::gui
