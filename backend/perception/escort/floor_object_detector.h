// Finding what the user pointed at: small things standing on the floor in
// the head camera's depth cloud (seed 000, experiment VI.A, "pick up an
// object on the ground"). Points above the floor are clustered by Euclidean
// distance (PCL); a cluster counts as an object when it is compact (walls,
// furniture and the wheelchair are larger), stands on the floor and is
// taller than floor noise.
//
// Frames: robot base frame (x forward, y left, z up), m.
// Thread-safety: not thread-safe (keeps a point buffer).
#pragma once

#include <memory>
#include <vector>

#include "backend/core/config/config.h"
#include "backend/msgs/manipulation_msgs.h"
#include "backend/perception/escort/rgbd_geometry.h"

namespace attendant::perception {

struct FloorObjectOptions {
  double floor_height = 0.04;       // m, points at or below are floor (noise included)
  double max_height = 0.5;          // m, points above are not on the object
  double min_range = 0.4;           // m, horizontal from the base centre
  double max_range = 3.5;           // m
  double cluster_tolerance = 0.08;  // m, neighbour distance within a cluster (sparse far away)
  int min_points = 8;               // smaller clusters are noise
  double max_extent = 0.35;         // m, horizontal size of the largest object
  double min_top = 0.08;            // m, the object's top must be at least this high
  double max_bottom = 0.10;         // m, and its lowest point this low (it stands on the floor)
  int stride = 4;                   // pixels between sampled depth pixels

  static FloorObjectOptions fromConfig(const Config& config);
};

class FloorObjectDetector {
 public:
  explicit FloorObjectDetector(const FloorObjectOptions& options);
  ~FloorObjectDetector();

  // The objects in one depth frame, nearest first; `candidate_points` set
  // to the above-floor points that were clustered.
  std::vector<msg::DetectedObject> detect(const cv::Mat& depth_mm, const RgbdGeometry& geometry,
                                          int* candidate_points = nullptr);

 private:
  struct Clustering;  // PCL stays in the .cpp
  FloorObjectOptions options_;
  std::unique_ptr<Clustering> clustering_;
  std::vector<PixelPoint> points_;
};

}  // namespace attendant::perception
