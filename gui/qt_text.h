// Backend strings (UTF-8 std::string) as Qt strings, for the adapters.
#pragma once

#include <QString>
#include <string>

namespace attendant::gui {

inline QString qs(const std::string& text) { return QString::fromStdString(text); }

}  // namespace attendant::gui
