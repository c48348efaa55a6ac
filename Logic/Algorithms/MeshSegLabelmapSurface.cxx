#include "MeshSegLabelmapSurface.h"

#include "MeshSegDecimation.h"
#include "MeshSegFormat.h"
#include "MeshSegMeshBuilder.h"
#include "MeshSegPolyDataConversion.h"
#include "MeshSegSelfIntersection.h"
#include "MeshSegSmoothing.h"

#include <itkImage.h>
#include <vtkDiscreteFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <climits>
#include <map>
#include <set>
#include <stdexcept>
#include <string>

namespace meshseg {

namespace {

using Matrix = itk::Matrix<double, 3, 3>;

std::string LabelName(double label) { return Format("%g", label); }

/// Index to physical offsets: direction * diag(spacing).
Matrix IndexToPhysical(const FloatImage3& image)
{
  Matrix m = image.GetDirection();
  for (unsigned r = 0; r < 3; ++r)
    for (unsigned c = 0; c < 3; ++c)
      m[r][c] *= image.GetSpacing()[c];
  return m;
}

void CheckSettings(const LabelmapSurfaceSettings& settings)
{
  if (settings.targetFaces < 0)
    throw std::invalid_argument("The target number of faces must be >= 0, got " + std::to_string(settings.targetFaces));
  if (!(settings.targetEdgeMm >= 0.0) || !std::isfinite(settings.targetEdgeMm))
    throw std::invalid_argument("The target edge length must be >= 0 mm and finite");
  if (settings.smoothingIterations < 0 || settings.smoothingIterations > MaxSmoothingIterations)
    throw std::invalid_argument("The smoothing iterations must be in [0, " + std::to_string(MaxSmoothingIterations) +
                                "], got " + std::to_string(settings.smoothingIterations));
  if (!(settings.constraint >= 0.0 && settings.constraint <= 1.0))
    throw std::invalid_argument("The smoothing constraint must be in [0, 1] voxels");
}

/// The voxels of a label and the box they fill (index space, inclusive).
struct LabelBox
{
  size_t voxels = 0;
  std::array<long long, 3> lower{ LLONG_MAX, LLONG_MAX, LLONG_MAX }, upper{ -1, -1, -1 };
};

/// The box of every label (or of \p only), in one pass over the rows' runs of equal values.
std::map<float, LabelBox> LabelBoxes(const FloatImage3& labelmap, const float* only = nullptr)
{
  const auto size = labelmap.GetLargestPossibleRegion().GetSize();
  const long long nx = static_cast<long long>(size[0]), ny = static_cast<long long>(size[1]),
                  nz = static_cast<long long>(size[2]);
  const float* values = labelmap.GetBufferPointer();
  std::map<float, LabelBox> boxes;
  for (long long k = 0; k < nz; ++k)
    for (long long j = 0; j < ny; ++j)
    {
      const float* row = values + (k * ny + j) * nx;
      for (long long start = 0, end = 0; start < nx; start = end)
      {
        const float value = row[start];
        for (end = start + 1; end < nx && row[end] == value;)
          ++end;
        if (!std::isfinite(value))
          throw std::invalid_argument("The labelmap has a value that is not finite at voxel (" + std::to_string(start) +
                                      ", " + std::to_string(j) + ", " + std::to_string(k) + ")");
        if (value == 0.0f || (only && value != *only))
          continue;
        LabelBox& box = boxes[value];
        box.voxels += static_cast<size_t>(end - start);
        box.lower = { std::min(box.lower[0], start), std::min(box.lower[1], j), std::min(box.lower[2], k) };
        box.upper = { std::max(box.upper[0], end - 1), std::max(box.upper[1], j), std::max(box.upper[2], k) };
      }
    }
  return boxes;
}

/// Steps 1 to 3: the voxel surface of the label in its box, in physical space.
SurfaceMesh VoxelSurface(const FloatImage3& labelmap, float label, const LabelBox& box)
{
  const auto size = labelmap.GetLargestPossibleRegion().GetSize();
  const long long nx = static_cast<long long>(size[0]), ny = static_cast<long long>(size[1]);
  const float* values = labelmap.GetBufferPointer();
  const std::array<long long, 3>& lower = box.lower;
  const std::array<long long, 3>& upper = box.upper;
  vtkNew<vtkImageData> mask; // the label's box and one voxel of background around it
  mask->SetExtent(static_cast<int>(lower[0] - 1), static_cast<int>(upper[0] + 1), static_cast<int>(lower[1] - 1),
                  static_cast<int>(upper[1] + 1), static_cast<int>(lower[2] - 1), static_cast<int>(upper[2] + 1));
  mask->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* out = static_cast<unsigned char*>(mask->GetScalarPointer());
  for (long long k = lower[2] - 1; k <= upper[2] + 1; ++k)
    for (long long j = lower[1] - 1; j <= upper[1] + 1; ++j)
      for (long long i = lower[0] - 1; i <= upper[0] + 1; ++i)
        *out++ = (i >= lower[0] && i <= upper[0] && j >= lower[1] && j <= upper[1] && k >= lower[2] && k <= upper[2] &&
                  values[(k * ny + j) * nx + i] == label)
                   ? 1
                   : 0;
  vtkNew<vtkDiscreteFlyingEdges3D> contour;
  contour->SetInputData(mask);
  contour->SetValue(0, 1.0);
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();
  contour->Update();
  vtkPolyData* surface = contour->GetOutput();
  const Matrix toPhysical = IndexToPhysical(labelmap);
  const auto origin = labelmap.GetOrigin();
  vtkPoints* points = surface->GetPoints();
  for (vtkIdType p = 0; p < surface->GetNumberOfPoints(); ++p)
  {
    double index[3];
    points->GetPoint(p, index);
    double physical[3];
    for (unsigned r = 0; r < 3; ++r)
      physical[r] = origin[r] + toPhysical[r][0] * index[0] + toPhysical[r][1] * index[1] + toPhysical[r][2] * index[2];
    points->SetPoint(p, physical);
  }
  return PolyDataToSurfaceMesh(surface, "the surface of label " + LabelName(label));
}

/// Step 4: smoothing, each vertex held within the constraint of its voxel-surface position.
void ConstrainedSmoothing(SurfaceMesh& mesh, const std::vector<Vec3>& voxelSurface, const Matrix& toIndex,
                          const Matrix& toPhysical, int iterations, double constraint)
{
  MeshSmoother smoother;
  for (int it = 0; it < iterations; ++it)
  {
    smoother.Smooth(mesh, SmoothingMethod::RecursiveUmbrella, 1);
    for (const auto vh : mesh.vertices())
    {
      const Vec3 moved = mesh.point(vh) - voxelSurface[vh.idx()];
      Vec3 index;
      for (unsigned r = 0; r < 3; ++r)
        index[r] = std::clamp(toIndex[r][0] * moved[0] + toIndex[r][1] * moved[1] + toIndex[r][2] * moved[2],
                              -constraint, constraint);
      Vec3 held;
      for (unsigned r = 0; r < 3; ++r)
        held[r] = toPhysical[r][0] * index[0] + toPhysical[r][1] * index[1] + toPhysical[r][2] * index[2];
      mesh.set_point(vh, voxelSurface[vh.idx()] + held);
    }
  }
}

/// Step 5: the vertices of intersecting triangles halfway back, until none intersect (after 30
/// halvings a vertex is back on the voxel surface within 1e-9 of a voxel, and then put there).
size_t RepairSelfIntersections(SurfaceMesh& mesh, const std::vector<Vec3>& voxelSurface)
{
  SelfIntersectionFinder finder;
  std::vector<int> faces(mesh.n_faces());
  std::iota(faces.begin(), faces.end(), 0);
  std::set<int> pulled;
  for (int round = 0; round <= 31; ++round)
  {
    const auto pairs = finder.IntersectingPairs(mesh, faces);
    if (pairs.empty())
      return pulled.size();
    std::set<int> vertices;
    for (const auto& pair : pairs)
      for (int f : pair)
        for (const auto vh : mesh.fv_range(SurfaceMesh::FaceHandle(f)))
          vertices.insert(vh.idx());
    for (int v : vertices)
    {
      const SurfaceMesh::VertexHandle vh(v);
      mesh.set_point(vh, round == 31 ? voxelSurface[v] : 0.5 * (mesh.point(vh) + voxelSurface[v]));
      pulled.insert(v);
    }
    faces = FacesAroundVertices(mesh, std::vector<int>(vertices.begin(), vertices.end()));
  }
  throw std::runtime_error("The surface intersects itself where the voxels do not let it go apart");
}

/// Step 6: decimation with a threshold that doubles while the mesh has more faces than \p target;
/// a step that would go below 0.8 of the target instead takes the threshold between the last two
/// (six bisections) whose result comes closest to the target from above or lands on it.
int DecimateTo(SurfaceMesh& mesh, size_t target)
{
  auto decimated = [&mesh](double threshold, SurfaceMesh& step) {
    step = mesh;
    return DecimateMesh(step, threshold).collapses > 0;
  };
  int steps = 0;
  double previous = 0.0;
  for (double threshold = DefaultDecimationThreshold; mesh.n_faces() > target && threshold <= 1.0;
       previous = threshold, threshold *= 2.0)
  {
    SurfaceMesh step;
    if (!decimated(threshold, step))
      continue;
    if (step.n_faces() < 0.8 * target) // too far: between the last threshold and this one
    {
      double low = previous, high = threshold;
      for (int bisection = 0; bisection < 6; ++bisection)
      {
        const double middle = 0.5 * (low + high);
        SurfaceMesh candidate;
        const bool changed = decimated(middle, candidate);
        if (changed && candidate.n_faces() >= 0.8 * target)
        {
          step = std::move(candidate);
          low = middle;
        }
        else
          high = middle;
      }
    }
    if (CountSelfIntersections(step) > 0)
      break;
    mesh = std::move(step);
    ++steps;
  }
  return steps;
}

int CountComponents(const SurfaceMesh& mesh)
{
  std::vector<char> seen(mesh.n_vertices(), 0);
  std::vector<int> stack;
  int components = 0;
  for (const auto start : mesh.vertices())
  {
    if (seen[start.idx()])
      continue;
    ++components;
    seen[start.idx()] = 1;
    stack.assign(1, start.idx());
    while (!stack.empty())
    {
      const SurfaceMesh::VertexHandle vh(stack.back());
      stack.pop_back();
      for (const auto next : mesh.vv_range(vh))
        if (!seen[next.idx()])
        {
          seen[next.idx()] = 1;
          stack.push_back(next.idx());
        }
    }
  }
  return components;
}

double SurfaceArea(const SurfaceMesh& mesh)
{
  double area = 0.0;
  for (const auto fh : mesh.faces())
  {
    auto corner = mesh.cfv_iter(fh);
    const Vec3 a = mesh.point(*corner), b = mesh.point(*++corner), c = mesh.point(*++corner);
    area += 0.5 * ((b - a) % (c - a)).norm();
  }
  return area;
}

} // namespace

namespace {

/// Steps 1 to 7 for a label whose box is known.
LabelmapSurface SurfaceOf(const FloatImage3& labelmap, float label, const LabelBox& box,
                          const LabelmapSurfaceSettings& settings)
{
  LabelmapSurface result;
  result.voxels = box.voxels;
  result.mesh = VoxelSurface(labelmap, label, box);
  SurfaceMesh& mesh = result.mesh;
  result.facesOfVoxelSurface = mesh.n_faces();
  std::vector<Vec3> voxelSurface(mesh.n_vertices());
  for (const auto vh : mesh.vertices())
    voxelSurface[vh.idx()] = mesh.point(vh);

  const Matrix toPhysical = IndexToPhysical(labelmap);
  ConstrainedSmoothing(mesh, voxelSurface, Matrix(toPhysical.GetInverse()), toPhysical, settings.smoothingIterations,
                       settings.constraint);
  result.verticesPulledBack = RepairSelfIntersections(mesh, voxelSurface);

  size_t target = static_cast<size_t>(settings.targetFaces);
  if (settings.targetEdgeMm > 0.0) // an equilateral triangle of that edge has area sqrt(3)/4 e^2
    target = static_cast<size_t>(SurfaceArea(mesh) / (std::sqrt(3.0) / 4.0 * settings.targetEdgeMm * settings.targetEdgeMm));
  if (target > 0)
    result.decimationSteps = DecimateTo(mesh, target);

  mesh.update_normals();
  const MeshCheckReport report = CheckSurfaceMesh(mesh);
  if (!report.closed || !report.manifold || CountSelfIntersections(mesh) > 0)
    throw std::runtime_error("The surface of label " + LabelName(label) + " could not be made a valid segmentation");
  result.components = CountComponents(mesh);
  return result;
}

} // namespace

LabelmapSurface LabelmapToMesh(const FloatImage3& labelmap, double label, const LabelmapSurfaceSettings& settings)
{
  CheckSettings(settings);
  if (!std::isfinite(label) || label == 0.0)
    throw std::invalid_argument("The label must be a finite value other than 0 (the background), got " + LabelName(label));
  const float value = static_cast<float>(label);
  const std::map<float, LabelBox> boxes = LabelBoxes(labelmap, &value);
  if (boxes.empty())
    throw std::invalid_argument("The labelmap has no voxel of label " + LabelName(label));
  return SurfaceOf(labelmap, value, boxes.begin()->second, settings);
}

std::vector<std::pair<double, LabelmapSurface>> LabelmapToMeshes(const FloatImage3& labelmap,
                                                                 const LabelmapSurfaceSettings& settings)
{
  CheckSettings(settings);
  std::vector<std::pair<double, LabelmapSurface>> surfaces;
  for (const auto& [label, box] : LabelBoxes(labelmap))
    surfaces.emplace_back(label, SurfaceOf(labelmap, label, box, settings));
  return surfaces;
}

std::vector<double> LabelsPresent(const FloatImage3& labelmap)
{
  std::vector<double> labels;
  for (const auto& entry : LabelBoxes(labelmap))
    labels.push_back(entry.first);
  return labels;
}

} // namespace meshseg
