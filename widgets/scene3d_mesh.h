// The 3D scene's geometry, apart from the widget: one-actor meshes (boxes
// and line sets with a colour per cell), point clouds as vertices, the
// occupancy grid as a texture image, the robot and wheelchair models, and
// the ray test that picks a person. Used by scene3d_view.cpp only; no Qt
// widgets here.
#pragma once

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <QColor>
#include <QPointF>
#include <QVector>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "widgets/scene3d_types.h"

namespace attendant::widgets::scene3d {

using Rgb = std::array<unsigned char, 3>;

inline Rgb rgbOf(const QColor& color) {
  return {static_cast<unsigned char>(color.red()), static_cast<unsigned char>(color.green()),
          static_cast<unsigned char>(color.blue())};
}

// Boxes and line sets built into one poly data with a colour per cell, so a
// whole model is one actor (one draw call).
class MeshBuilder {
 public:
  MeshBuilder() {
    colors_->SetNumberOfComponents(3);
    colors_->SetName("colors");
  }

  // A box centred at (x, y, z), turned by `yaw` about z.
  void box(double x, double y, double z, double yaw, double lx, double ly, double lz,
           const Rgb& color) {
    const double c = std::cos(yaw);
    const double s = std::sin(yaw);
    vtkIdType ids[8];
    for (int i = 0; i < 8; ++i) {
      const double dx = ((i & 1) ? 0.5 : -0.5) * lx;
      const double dy = ((i & 2) ? 0.5 : -0.5) * ly;
      const double dz = ((i & 4) ? 0.5 : -0.5) * lz;
      ids[i] = points_->InsertNextPoint(x + c * dx - s * dy, y + s * dx + c * dy, z + dz);
    }
    // Faces wound outwards: -z, +z, -y, +y, -x, +x.
    static constexpr int kFaces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                         {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& face : kFaces) {
      const vtkIdType quad[4] = {ids[face[0]], ids[face[1]], ids[face[2]], ids[face[3]]};
      polys_->InsertNextCell(4, quad);
      colors_->InsertNextTypedTuple(color.data());
    }
  }

  void polyline(const QVector<QPointF>& points, double z, const Rgb& color) {
    if (points.size() < 2) return;
    std::vector<vtkIdType> ids;
    ids.reserve(static_cast<std::size_t>(points.size()));
    for (const QPointF& p : points) ids.push_back(points_->InsertNextPoint(p.x(), p.y(), z));
    lines_->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    line_colors_.push_back(color);
  }

  void segment(double x0, double y0, double x1, double y1, double z, const Rgb& color) {
    polyline({QPointF(x0, y0), QPointF(x1, y1)}, z, color);
  }

  // VTK orders cell data verts, lines, polys: line colours come first.
  void build(vtkPolyData* out) {
    vtkNew<vtkUnsignedCharArray> colors;
    colors->SetNumberOfComponents(3);
    colors->SetName("colors");
    for (const Rgb& c : line_colors_) colors->InsertNextTypedTuple(c.data());
    for (vtkIdType i = 0; i < colors_->GetNumberOfTuples(); ++i) {
      colors->InsertNextTypedTuple(colors_->GetPointer(3 * i));
    }
    out->Initialize();
    out->SetPoints(points_);
    out->SetLines(lines_);
    out->SetPolys(polys_);
    out->GetCellData()->SetScalars(colors);
  }

 private:
  vtkNew<vtkPoints> points_;
  vtkNew<vtkCellArray> polys_;
  vtkNew<vtkCellArray> lines_;
  vtkNew<vtkUnsignedCharArray> colors_;
  std::vector<Rgb> line_colors_;
};

// Points as vertices, each with its own colour when `rgb` is given.
void fillPoints(const std::vector<float>& xyz, const std::vector<std::uint8_t>* rgb,
                vtkPolyData* out);
// The occupancy grid as an RGB image, one texel per cell (ROS convention:
// free light, occupied dark, unknown a faint tint of the background).
void fillOccupancyImage(const SceneOccupancyGrid& grid, vtkImageData* image);
vtkSmartPointer<vtkMatrix4x4> poseMatrix(const ScenePose& pose);
// a then b, both in the floor plane.
ScenePose compose(const ScenePose& a, const ScenePose& b);
// The robot, white, in its own frame: a wheeled base with a mast to the
// chest camera, or a humanoid (legs, torso, arms, head).
void buildRobot(SceneRobotKind kind, vtkPolyData* out);
// A wheelchair in its model frame (floor below the grip bar's centre, x
// forward): handles at the origin, seat and wheels ahead of them.
void buildWheelchair(vtkPolyData* out);

using Vec3 = std::array<double, 3>;
// The first point of the segment from -> to (as a fraction t in [0, 1] of
// its length) on the upright cylinder of `person`: its side between the
// floor and the top, or its top cap. Nothing when the segment misses it.
std::optional<double> segmentHitsPerson(const Vec3& from, const Vec3& to,
                                        const ScenePerson& person);

}  // namespace attendant::widgets::scene3d
