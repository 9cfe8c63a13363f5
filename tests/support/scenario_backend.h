// An embedded backend on one of the shipped scenarios, for tests.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "backend/core/status.h"
#include "backend/runtime/backend.h"
#include "tests/support/test_paths.h"

namespace attendant::testing {

// The scenario `name` of sessions/scenarios/ with the config overrides
// `settings` (key=value); the error names the setting or the scenario that
// did not load.
inline Result<std::unique_ptr<Backend>> backendOnScenario(
    const std::string& name, const std::vector<std::string>& settings = {}) {
  BackendOptions options;
  options.scenario_path = sourceDir() + "/sessions/scenarios/" + name;
  for (const std::string& setting : settings) {
    if (Status applied = options.config.applyAssignment(setting); !applied.isOk()) return applied;
  }
  return Backend::create(std::move(options));
}

}  // namespace attendant::testing
