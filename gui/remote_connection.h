// `attendant --connect ENDPOINT [--keys DIR]`: a Backend facade over a remote
// backend (RemoteSource), so every view, the recorder and the command pad
// work as with the embedded backend.
#pragma once

#include <memory>
#include <string>

#include "backend/core/config/config.h"
#include "backend/runtime/backend.h"

namespace attendant::gui {

struct RemoteConnectionRequest {
  std::string endpoint;      // tcp://HOST:PORT of `attendant-backend --listen`
  std::string keys_dir;      // "" for an unencrypted loopback backend
  std::string console_name;  // in the robot's audit log
};

// Connects and mirrors the robot's config. `local` gives the console's own
// link settings (transport.*). Errors name the endpoint or key file.
Result<std::unique_ptr<Backend>> connectRemoteBackend(const RemoteConnectionRequest& request,
                                                      const Config& local);

}  // namespace attendant::gui
