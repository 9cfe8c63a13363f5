#include "gui/remote_connection.h"

#include "backend/io/transport/remote_source.h"

namespace attendant::gui {

Result<std::unique_ptr<Backend>> connectRemoteBackend(const RemoteConnectionRequest& request,
                                                      const Config& local) {
  auto endpoint = io::parseEndpoint(request.endpoint);
  if (!endpoint.isOk())
    return Status(StatusCode::kInvalidArgument, "--connect: " + endpoint.status().message());
  std::optional<io::ClientKeys> keys;
  if (!request.keys_dir.empty()) {
    auto loaded = io::ClientKeys::loadDirectory(request.keys_dir);
    if (!loaded.isOk())
      return Status(StatusCode::kInvalidArgument, "--keys: " + loaded.status().message());
    keys = std::move(loaded.value());
  }
  auto source =
      io::RemoteSource::open(endpoint.value(), std::move(keys),
                             io::RemoteSourceOptions::fromConfig(local, request.console_name));
  if (!source.isOk()) return source.status();
  auto config = source.value()->remoteConfig();
  if (!config.isOk()) return config.status();
  const std::uint64_t seed = source.value()->description().seed();
  return Backend::createWithSource(std::move(source.value()), std::move(config.value()), seed);
}

}  // namespace attendant::gui
