#include "backend/apps/eval/eval_paths.h"

#include <filesystem>
#include <system_error>

namespace attendant {

Status checkInputFile(const std::string& option, const std::string& path, const std::string& what) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (!std::filesystem::exists(status)) {
    return notFound(option + " '" + path + "': no such file; allowed: " + what);
  }
  if (!std::filesystem::is_regular_file(status)) {
    return invalidArgument(option + " '" + path + "' is not a regular file; allowed: " + what);
  }
  return Status::ok();
}

Status checkOutputPrefix(const std::string& option, const std::string& prefix) {
  if (prefix.empty() || prefix.back() == '/') {
    return invalidArgument(option + " '" + prefix +
                           "': allowed: a path prefix ending in a file stem (e.g. /tmp/map)");
  }
  std::filesystem::path folder = std::filesystem::path(prefix).parent_path();
  if (folder.empty()) folder = ".";
  std::error_code error;
  if (!std::filesystem::is_directory(folder, error)) {
    return notFound(option + " '" + prefix + "': folder '" + folder.string() +
                    "' does not exist; allowed: a path prefix in an existing folder");
  }
  return Status::ok();
}

}  // namespace attendant
