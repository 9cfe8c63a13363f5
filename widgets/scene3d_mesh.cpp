#include "widgets/scene3d_mesh.h"

#include <vtkIdTypeArray.h>
#include <vtkPointData.h>

#include <algorithm>

namespace attendant::widgets::scene3d {
namespace {

constexpr int kOccupiedPercent = 65;  // map_server's occupied_thresh
constexpr int kFreePercent = 20;      // map_server's free_thresh, rounded

// Occupancy (ROS convention) -> texel colour: free light, occupied dark, in
// between a grey ramp, unknown a faint tint of the background (so the ground
// grid still reads through it). Indexed by the cell's byte.
std::array<Rgb, 256> occupancyPalette() {
  constexpr Rgb kFree{205, 208, 212};
  constexpr Rgb kOccupied{18, 18, 22};
  constexpr Rgb kUnknown{52, 56, 64};
  std::array<Rgb, 256> palette;
  for (int byte = 0; byte < 256; ++byte) {
    const int value = static_cast<std::int8_t>(static_cast<std::uint8_t>(byte));
    if (value < 0) {
      palette[byte] = kUnknown;
      continue;
    }
    const double t = std::clamp(
        static_cast<double>(value - kFreePercent) / (kOccupiedPercent - kFreePercent), 0.0, 1.0);
    for (int k = 0; k < 3; ++k) {
      palette[byte][k] =
          static_cast<unsigned char>(std::lround((1.0 - t) * kFree[k] + t * kOccupied[k]));
    }
  }
  return palette;
}

}  // namespace

// Points as vertices, each with its own colour when `rgb` is given.
void fillPoints(const std::vector<float>& xyz, const std::vector<std::uint8_t>* rgb,
                vtkPolyData* out) {
  const vtkIdType n = static_cast<vtkIdType>(xyz.size() / 3);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i) points->SetPoint(i, xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
  // One vertex cell per point: offsets 0..n, connectivity 0..n-1.
  vtkNew<vtkIdTypeArray> offsets;
  vtkNew<vtkIdTypeArray> connectivity;
  offsets->SetNumberOfValues(n + 1);
  connectivity->SetNumberOfValues(n);
  for (vtkIdType i = 0; i < n; ++i) {
    offsets->SetValue(i, i);
    connectivity->SetValue(i, i);
  }
  offsets->SetValue(n, n);
  vtkNew<vtkCellArray> verts;
  verts->SetData(offsets, connectivity);
  out->Initialize();
  out->SetPoints(points);
  out->SetVerts(verts);
  if (rgb != nullptr && rgb->size() == xyz.size()) {
    vtkNew<vtkUnsignedCharArray> colors;
    colors->SetNumberOfComponents(3);
    colors->SetNumberOfTuples(n);
    std::copy(rgb->begin(), rgb->end(), colors->GetPointer(0));
    out->GetPointData()->SetScalars(colors);
  }
}

// The grid as an RGB image, one texel per cell, cell (0, 0) first: VTK's
// image order (x fastest) is the grid's row-major order.
void fillOccupancyImage(const SceneOccupancyGrid& grid, vtkImageData* image) {
  static const std::array<Rgb, 256> palette = occupancyPalette();
  image->SetDimensions(static_cast<int>(grid.width), static_cast<int>(grid.height), 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* out = static_cast<unsigned char*>(image->GetScalarPointer());
  for (const std::int8_t cell : grid.cells) {
    const Rgb& c = palette[static_cast<std::uint8_t>(cell)];
    out[0] = c[0];
    out[1] = c[1];
    out[2] = c[2];
    out += 3;
  }
  image->Modified();
}

vtkSmartPointer<vtkMatrix4x4> poseMatrix(const ScenePose& pose) {
  auto matrix = vtkSmartPointer<vtkMatrix4x4>::New();
  const double c = std::cos(pose.yaw);
  const double s = std::sin(pose.yaw);
  matrix->SetElement(0, 0, c);
  matrix->SetElement(0, 1, -s);
  matrix->SetElement(1, 0, s);
  matrix->SetElement(1, 1, c);
  matrix->SetElement(0, 3, pose.x);
  matrix->SetElement(1, 3, pose.y);
  return matrix;
}

ScenePose compose(const ScenePose& a, const ScenePose& b) {
  const double c = std::cos(a.yaw);
  const double s = std::sin(a.yaw);
  return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, a.yaw + b.yaw};
}

// The robot, white, in its own frame: a wheeled base with a mast to the
// chest camera, or a humanoid (legs, torso, arms, head).
void buildRobot(SceneRobotKind kind, vtkPolyData* out) {
  MeshBuilder mesh;
  const Rgb white{235, 235, 235};
  const Rgb dark{150, 150, 155};
  if (kind == SceneRobotKind::kBase) {
    mesh.box(0.0, 0.0, 0.15, 0.0, 0.50, 0.45, 0.22, white);  // base
    mesh.box(0.0, 0.0, 0.72, 0.0, 0.12, 0.12, 0.92, white);  // mast
    mesh.box(0.10, 0.0, 1.35, 0.0, 0.08, 0.28, 0.07, dark);  // chest camera
    mesh.box(0.30, 0.0, 0.30, 0.0, 0.10, 0.08, 0.08, dark);  // laser (also shows forward)
  } else {
    mesh.box(0.0, 0.09, 0.42, 0.0, 0.12, 0.10, 0.84, white);  // legs
    mesh.box(0.0, -0.09, 0.42, 0.0, 0.12, 0.10, 0.84, white);
    mesh.box(0.0, 0.0, 1.07, 0.0, 0.22, 0.34, 0.46, white);    // torso
    mesh.box(0.12, 0.23, 1.12, 0.0, 0.30, 0.08, 0.08, white);  // arms reaching forward
    mesh.box(0.12, -0.23, 1.12, 0.0, 0.30, 0.08, 0.08, white);
    mesh.box(0.0, 0.0, 1.42, 0.0, 0.18, 0.16, 0.20, white);  // head
    mesh.box(0.08, 0.0, 1.45, 0.0, 0.05, 0.12, 0.05, dark);  // head camera (forward)
  }
  mesh.build(out);
}

// A wheelchair in its model frame (floor below the grip bar's centre, x
// forward): handles at the origin, seat and wheels ahead of them.
void buildWheelchair(vtkPolyData* out) {
  MeshBuilder mesh;
  const Rgb frame{120, 170, 230};
  const Rgb wheel{70, 90, 120};
  mesh.box(0.02, 0.0, 0.95, 0.0, 0.04, 0.56, 0.04, frame);  // grip bar
  mesh.box(0.06, 0.0, 0.72, 0.0, 0.04, 0.46, 0.44, frame);  // backrest
  mesh.box(0.30, 0.0, 0.50, 0.0, 0.46, 0.46, 0.06, frame);  // seat
  mesh.box(0.58, 0.0, 0.12, 0.0, 0.06, 0.40, 0.04, frame);  // footrest
  for (double side : {-1.0, 1.0}) {
    mesh.box(0.22, side * 0.28, 0.30, 0.0, 0.60, 0.03, 0.60, wheel);  // big wheels
    mesh.box(0.60, side * 0.22, 0.08, 0.0, 0.14, 0.03, 0.14, wheel);  // casters
  }
  mesh.build(out);
}

// The first point of the segment from -> to (as a fraction t in [0, 1] of
// its length) on the upright cylinder of `person`: its side between the
// floor and the top, or its top cap. Nothing when the segment misses it.
std::optional<double> segmentHitsPerson(const Vec3& from, const Vec3& to,
                                        const ScenePerson& person) {
  const Vec3 d{to[0] - from[0], to[1] - from[1], to[2] - from[2]};
  const double ox = from[0] - person.x;
  const double oy = from[1] - person.y;
  const double r2 = person.radius * person.radius;
  std::optional<double> best;
  auto consider = [&](double t) {
    if (t >= 0.0 && t <= 1.0 && (!best || t < *best)) best = t;
  };
  // Side: |o + t d|^2 = r^2 in the floor plane, the nearer root, inside 0..height.
  const double a = d[0] * d[0] + d[1] * d[1];
  if (a > 1e-12) {
    const double b = 2.0 * (ox * d[0] + oy * d[1]);
    const double c = ox * ox + oy * oy - r2;
    const double disc = b * b - 4.0 * a * c;
    if (disc >= 0.0) {
      const double t = (-b - std::sqrt(disc)) / (2.0 * a);
      const double z = from[2] + t * d[2];
      if (z >= 0.0 && z <= person.height) consider(t);
    }
  }
  // Top cap (what the top view sees).
  if (std::abs(d[2]) > 1e-12) {
    const double t = (person.height - from[2]) / d[2];
    const double x = ox + t * d[0];
    const double y = oy + t * d[1];
    if (x * x + y * y <= r2) consider(t);
  }
  return best;
}

}  // namespace attendant::widgets::scene3d
