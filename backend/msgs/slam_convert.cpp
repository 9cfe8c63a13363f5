#include "backend/msgs/slam_convert.h"

#include <cstring>

namespace attendant::msg {

namespace {
constexpr const char* kOccupancyField = "occupancy";
}  // namespace

void toProto(const MapPose& in, ::attendant::MapPose* out) {
  toProto(in.header.stamp, out->mutable_timestamp());
  out->set_frame_id(in.header.frame_id);
  toProto(in.pose.toIsometry(), out->mutable_pose());
  toProto(in.odometry.toIsometry(), out->mutable_odometry());
  out->set_matched(in.matched);
  out->set_match_score(in.match_score);
  out->set_scans(in.scans);
  out->set_localising(in.localising);
}

MapPose fromProto(const ::attendant::MapPose& in) {
  MapPose out;
  out.header = {fromProto(in.timestamp()), in.frame_id()};
  out.pose = toPose2D(fromProto(in.pose()));
  out.odometry = toPose2D(fromProto(in.odometry()));
  out.matched = in.matched();
  out.match_score = in.match_score();
  out.scans = in.scans();
  out.localising = in.localising();
  return out;
}

void toProto(const OccupancyMap& in, ::foxglove::Grid* out) {
  toProto(in.header.stamp, out->mutable_timestamp());
  out->set_frame_id(in.header.frame_id);
  toProto(Pose2D{in.origin_x, in.origin_y, 0.0}.toIsometry(), out->mutable_pose());
  out->set_column_count(in.width);
  out->mutable_cell_size()->set_x(in.resolution);
  out->mutable_cell_size()->set_y(in.resolution);
  out->set_row_stride(in.width);
  out->set_cell_stride(1);
  auto* field = out->add_fields();
  field->set_name(kOccupancyField);
  field->set_offset(0);
  field->set_type(::foxglove::PackedElementField::INT8);
  out->set_data(reinterpret_cast<const char*>(in.cells.data()), in.cells.size());
}

// Reads grids of one INT8 (or UINT8) cell per byte, as written above; any
// other layout gives an empty map (the header and geometry kept).
OccupancyMap fromProto(const ::foxglove::Grid& in) {
  OccupancyMap out;
  out.header = {fromProto(in.timestamp()), in.frame_id()};
  const Pose2D origin = toPose2D(fromProto(in.pose()));
  out.origin_x = origin.x;
  out.origin_y = origin.y;
  out.resolution = in.cell_size().x();
  out.width = in.column_count();
  const bool one_byte_cells = in.cell_stride() == 1 && in.row_stride() == in.column_count() &&
                              in.fields_size() == 1 && in.fields(0).offset() == 0;
  if (!one_byte_cells || in.column_count() == 0 || in.data().size() % in.column_count() != 0) {
    out.width = 0;
    return out;
  }
  out.height = static_cast<std::uint32_t>(in.data().size() / in.column_count());
  out.cells.resize(in.data().size());
  std::memcpy(out.cells.data(), in.data().data(), in.data().size());
  return out;
}

}  // namespace attendant::msg
