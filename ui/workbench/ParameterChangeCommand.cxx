#include "ParameterChangeCommand.h"

#include <QStringList>

#include <nlohmann/json.hpp>

#include <utility>

namespace plush {
namespace {

// The parameters as JSON without the seam edits, so two values compare key by key.
nlohmann::json comparable(const Parameters& p) {
  nlohmann::json j = nlohmann::json::parse(parametersToJson(p));
  j.erase("seam_edits");
  return j;
}

QString valueText(const nlohmann::json& v) {
  if (v.is_string()) return QString::fromStdString(v.get<std::string>());
  if (v.is_number()) return QString::number(v.get<double>());  // 1, not 1.0
  return QString::fromStdString(v.dump());
}

}  // namespace

ParameterChangeCommand::ParameterChangeCommand(const Parameters& before, const Parameters& after,
                                               std::function<void(const Parameters&)> apply)
    : before_(before), after_(after), apply_(std::move(apply)) {
  setText(describe(before, after));
}

void ParameterChangeCommand::redo() { apply_(after_); }

void ParameterChangeCommand::undo() { apply_(before_); }

QString ParameterChangeCommand::describe(const Parameters& before, const Parameters& after) {
  const nlohmann::json a = comparable(before), b = comparable(after);
  QStringList keys;
  for (const auto& [key, value] : b.items())
    if (!a.contains(key) || a[key] != value) keys << QString::fromStdString(key);
  if (keys.size() == 1) {
    const std::string key = keys.front().toStdString();
    return QString("%1 %2 \u2192 %3").arg(keys.front(), a.contains(key) ? valueText(a[key]) : "-", valueText(b[key]));
  }
  if (keys.isEmpty()) return "Parameters";
  const QString last = keys.takeLast();
  return keys.join(", ") + " and " + last;
}

bool ParameterChangeCommand::same(const Parameters& a, const Parameters& b) { return comparable(a) == comparable(b); }

}  // namespace plush
