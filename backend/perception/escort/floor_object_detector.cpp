#include "backend/perception/escort/floor_object_detector.h"

// The clustering template is instantiated here, not taken from
// libpcl_segmentation (see this module's CMakeLists.txt: its libpcl_ml
// dependency would shadow libsvm).
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/impl/extract_clusters.hpp>

#include <algorithm>

namespace attendant::perception {

struct FloorObjectDetector::Clustering {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud{new pcl::PointCloud<pcl::PointXYZ>};
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree{new pcl::search::KdTree<pcl::PointXYZ>};
};

FloorObjectOptions FloorObjectOptions::fromConfig(const Config& c) {
  FloorObjectOptions o;
  o.floor_height = c.getDouble("escort.object_floor_height");
  o.max_range = c.getDouble("escort.object_max_range");
  o.cluster_tolerance = c.getDouble("escort.object_cluster_tolerance");
  o.min_points = static_cast<int>(c.getInt("escort.object_min_points"));
  o.max_extent = c.getDouble("escort.object_max_extent");
  o.min_top = c.getDouble("escort.object_min_top");
  return o;
}

FloorObjectDetector::FloorObjectDetector(const FloorObjectOptions& options)
    : options_(options), clustering_(std::make_unique<Clustering>()) {}

FloorObjectDetector::~FloorObjectDetector() = default;

std::vector<msg::DetectedObject> FloorObjectDetector::detect(const cv::Mat& depth_mm,
                                                             const RgbdGeometry& geometry,
                                                             int* candidate_points) {
  points_.clear();
  geometry.backprojectGrid(depth_mm, cv::Rect(0, 0, depth_mm.cols, depth_mm.rows), options_.stride,
                           &points_);
  pcl::PointCloud<pcl::PointXYZ>& cloud = *clustering_->cloud;
  cloud.clear();
  const double min_range2 = options_.min_range * options_.min_range;
  const double max_range2 = options_.max_range * options_.max_range;
  for (const PixelPoint& p : points_) {
    const Eigen::Vector3f& q = p.point;
    const double range2 = q.x() * q.x() + q.y() * q.y();
    if (q.z() <= options_.floor_height || q.z() > options_.max_height) continue;
    if (range2 < min_range2 || range2 > max_range2) continue;
    cloud.push_back(pcl::PointXYZ(q.x(), q.y(), q.z()));
  }
  if (candidate_points != nullptr) *candidate_points = static_cast<int>(cloud.size());
  std::vector<msg::DetectedObject> objects;
  if (static_cast<int>(cloud.size()) < options_.min_points) return objects;

  clustering_->tree->setInputCloud(clustering_->cloud);
  std::vector<pcl::PointIndices> clusters;
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> extraction;
  extraction.setClusterTolerance(options_.cluster_tolerance);
  extraction.setMinClusterSize(options_.min_points);
  extraction.setMaxClusterSize(static_cast<int>(cloud.size()));
  extraction.setSearchMethod(clustering_->tree);
  extraction.setInputCloud(clustering_->cloud);
  extraction.extract(clusters);

  for (const pcl::PointIndices& cluster : clusters) {
    Eigen::Vector3f low = Eigen::Vector3f::Constant(1e9f), high = -low;
    Eigen::Vector3f sum = Eigen::Vector3f::Zero();
    for (int index : cluster.indices) {
      const Eigen::Vector3f p = cloud[static_cast<std::size_t>(index)].getVector3fMap();
      low = low.cwiseMin(p);
      high = high.cwiseMax(p);
      sum += p;
    }
    const Eigen::Vector3f extent = high - low;
    // Walls and furniture are wider; noise is flatter; a thing on a table
    // or a hand does not reach down to the floor.
    if (extent.x() > options_.max_extent || extent.y() > options_.max_extent) continue;
    if (high.z() < options_.min_top || low.z() > options_.max_bottom) continue;
    msg::DetectedObject object;
    object.centroid = (sum / static_cast<float>(cluster.indices.size())).cast<double>();
    object.size = extent.cast<double>();
    object.points = static_cast<std::uint32_t>(cluster.indices.size());
    objects.push_back(object);
  }
  const auto range2 = [](const msg::DetectedObject& o) {
    return o.centroid.x() * o.centroid.x() + o.centroid.y() * o.centroid.y();
  };
  std::sort(objects.begin(), objects.end(),
            [&](const auto& a, const auto& b) { return range2(a) < range2(b); });
  return objects;
}

}  // namespace attendant::perception
