#include "carmen_log.h"

#include <zlib.h>

#include <cmath>
#include <cstring>
#include <sstream>

namespace attendant::perception::testing {

std::vector<CarmenScan> readCarmenLog(const std::string& path) {
  std::vector<CarmenScan> scans;
  gzFile file = gzopen(path.c_str(), "rb");
  if (file == nullptr) return scans;
  std::vector<char> line(1 << 16);
  while (gzgets(file, line.data(), static_cast<int>(line.size())) != nullptr) {
    if (std::strncmp(line.data(), "FLASER ", 7) != 0) continue;
    std::istringstream in(line.data() + 7);
    int n = 0;
    in >> n;
    if (!in || n <= 0) continue;
    CarmenScan scan;
    scan.ranges.resize(static_cast<std::size_t>(n));
    for (double& r : scan.ranges) in >> r;
    std::string host;
    double ipc_stamp = 0.0;
    in >> scan.pose.x >> scan.pose.y >> scan.pose.yaw >> scan.odometry.x >> scan.odometry.y >>
        scan.odometry.yaw >> ipc_stamp >> host >> scan.stamp;
    if (!in) continue;
    scans.push_back(std::move(scan));
  }
  gzclose(file);
  return scans;
}

msg::LaserScan toLaserScan(const CarmenScan& scan) {
  msg::LaserScan out;
  const double n = static_cast<double>(scan.ranges.size());
  out.start_angle = -kPi / 2.0;
  out.end_angle = -kPi / 2.0 + (n - 1.0) * kPi / n;
  out.ranges = scan.ranges;
  out.header.stamp = Stamp::fromSeconds(scan.stamp);
  return out;
}

}  // namespace attendant::perception::testing
