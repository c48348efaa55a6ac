#include "MeshSegSurfaceComparison.h"

#include "MeshSegImageGeometry.h"
#include "MeshSegLabelmap.h"
#include "MeshSegLabelmapSurface.h"
#include "MeshSegMeshBuilder.h"
#include "MeshSegPolyDataConversion.h"

#include <itkImage.h>
#include <vtkGenericCell.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkStaticCellLocator.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

namespace meshseg {

namespace {

struct Sample
{
  Vec3 point, normal;
  double weight;
};

/// The centroids of the k^2 equal triangles of each face (see the header).
std::vector<Sample> SampleSurface(const SurfaceMesh& mesh, double density)
{
  std::vector<Sample> samples;
  for (const auto fh : mesh.faces())
  {
    auto corner = mesh.cfv_iter(fh);
    const Vec3 a = mesh.point(*corner), b = mesh.point(*++corner), c = mesh.point(*++corner);
    const Vec3 cross = (b - a) % (c - a);
    const double area = 0.5 * cross.norm();
    if (area <= 0.0)
      continue;
    const Vec3 normal = cross / (2.0 * area);
    const int k = std::max(1, static_cast<int>(std::ceil(std::sqrt(area * density))));
    const double weight = area / (static_cast<double>(k) * k);
    const auto add = [&](double u, double v) { samples.push_back({ a + u * (b - a) + v * (c - a), normal, weight }); };
    for (int i = 0; i < k; ++i)
      for (int j = 0; i + j < k; ++j)
      {
        add((i + 1.0 / 3.0) / k, (j + 1.0 / 3.0) / k); // the upright triangle at (i, j)
        if (i + j < k - 1)
          add((i + 2.0 / 3.0) / k, (j + 2.0 / 3.0) / k); // the inverted one beside it
      }
  }
  return samples;
}

/// mm: a closest-point query on the sample's own surface finds it within about 1e-15 mm.
constexpr double RoundingOfTheClosestPoint = 1e-9;

struct Directed
{
  std::vector<double> distance, weight;
  double area = 0.0, weightedDistance = 0.0, weightedAngle = 0.0, withinTolerance = 0.0;
};

/// The angle between \p normal and the surface at \p closest on face \p face: where the closest
/// point lies on an edge or a corner, the surface there has the normals of every face that meets
/// it, and the smallest angle counts (a turned cube's face is not compared with its side).
double NormalDeviation(const SurfaceMesh& to, const std::vector<Vec3>& normals, int face, const double closest[3],
                       const Vec3& normal)
{
  const SurfaceMesh::FaceHandle fh(face);
  SurfaceMesh::VertexHandle corners[3];
  int c = 0;
  for (const auto vh : to.fv_range(fh))
    corners[c++] = vh;
  const Vec3 a = to.point(corners[0]), b = to.point(corners[1]), p(closest[0], closest[1], closest[2]);
  const Vec3 e0 = b - a, e1 = to.point(corners[2]) - a, d = p - a;
  const double d00 = dot(e0, e0), d01 = dot(e0, e1), d11 = dot(e1, e1), d20 = dot(d, e0), d21 = dot(d, e1);
  const double denominator = d00 * d11 - d01 * d01;
  const double v = denominator > 0.0 ? (d11 * d20 - d01 * d21) / denominator : 0.0;
  const double w = denominator > 0.0 ? (d00 * d21 - d01 * d20) / denominator : 0.0;
  const double weights[3] = { 1.0 - v - w, v, w };
  constexpr double OnTheBorder = 1e-7;
  std::vector<int> faces{ face };
  for (int k = 0; k < 3; ++k)
    if (weights[k] > 1.0 - OnTheBorder) // on corner k: every face around it
      for (const auto around : to.vf_range(corners[k]))
        faces.push_back(around.idx());
  for (int k = 0; k < 3; ++k)
    if (std::abs(weights[k]) < OnTheBorder) // on the edge opposite corner k: the face across it
      for (const auto heh : to.fh_range(fh))
        if (to.from_vertex_handle(heh) == corners[(k + 1) % 3] && to.to_vertex_handle(heh) == corners[(k + 2) % 3] &&
            !to.is_boundary(to.opposite_halfedge_handle(heh)))
          faces.push_back(to.face_handle(to.opposite_halfedge_handle(heh)).idx());
  double smallest = 180.0;
  for (int f : faces)
    smallest = std::min(smallest, std::acos(std::clamp(dot(normal, normals[static_cast<size_t>(f)]), -1.0, 1.0)) * 180.0 / M_PI);
  return smallest;
}

Directed Measure(const std::vector<Sample>& samples, const SurfaceMesh& to, double tolerance)
{
  vtkSmartPointer<vtkPolyData> surface = SurfaceMeshToPolyData(to); // cell i is face i
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(surface);
  locator->BuildLocator();
  std::vector<Vec3> normals(to.n_faces());
  for (const auto fh : to.faces())
  {
    auto corner = to.cfv_iter(fh);
    const Vec3 a = to.point(*corner), b = to.point(*++corner), c = to.point(*++corner);
    const Vec3 cross = (b - a) % (c - a);
    const double norm = cross.norm();
    normals[fh.idx()] = norm > 0.0 ? cross / norm : cross;
  }
  vtkNew<vtkGenericCell> cell;
  Directed d;
  d.distance.reserve(samples.size());
  d.weight.reserve(samples.size());
  for (const Sample& s : samples)
  {
    double point[3] = { s.point[0], s.point[1], s.point[2] }, closest[3], squared = 0.0;
    vtkIdType cellId = -1;
    int subId = 0;
    locator->FindClosestPoint(point, closest, cell, cellId, subId, squared);
    const double distance = std::sqrt(squared);
    d.distance.push_back(distance);
    d.weight.push_back(s.weight);
    d.area += s.weight;
    d.weightedDistance += s.weight * distance;
    d.weightedAngle += s.weight * NormalDeviation(to, normals, static_cast<int>(cellId), closest, s.normal);
    if (distance <= tolerance + RoundingOfTheClosestPoint)
      d.withinTolerance += s.weight;
  }
  return d;
}

/// The area-weighted 95th percentile of the directed distances.
double Percentile95(const Directed& d)
{
  std::vector<size_t> order(d.distance.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t x, size_t y) { return d.distance[x] < d.distance[y]; });
  double covered = 0.0;
  for (size_t i : order)
  {
    covered += d.weight[i];
    if (covered >= 0.95 * d.area)
      return d.distance[i];
  }
  return order.empty() ? 0.0 : d.distance[order.back()];
}

void CheckMesh(const SurfaceMesh& mesh, const char* which)
{
  if (mesh.n_faces() == 0 || !CheckSurfaceMesh(mesh).closed)
    throw std::invalid_argument(std::string("Compare: mesh ") + which + " is not a closed surface");
}

void CheckArguments(double tolerance, double density)
{
  if (!(tolerance >= 0.0) || !std::isfinite(tolerance))
    throw std::invalid_argument("Compare: the tolerance must be >= 0 mm and finite");
  if (!(density > 0.0) || !std::isfinite(density))
    throw std::invalid_argument("Compare: the sampling density must be > 0 samples per mm^2");
}

/// The surface measures of two surfaces (distances, normals, surface Dice).
SurfaceComparison CompareSurfaces(const SurfaceMesh& a, const SurfaceMesh& b, double tolerance, double density)
{
  const std::vector<Sample> samplesA = SampleSurface(a, density), samplesB = SampleSurface(b, density);
  const Directed ab = Measure(samplesA, b, tolerance), ba = Measure(samplesB, a, tolerance);
  SurfaceComparison c;
  c.samplesA = samplesA.size();
  c.samplesB = samplesB.size();
  c.samplesPerMm2 = density;
  c.tolerance = tolerance;
  c.meanAToB = ab.weightedDistance / ab.area;
  c.meanBToA = ba.weightedDistance / ba.area;
  c.averageSymmetric = (ab.weightedDistance + ba.weightedDistance) / (ab.area + ba.area);
  c.hausdorff = std::max(*std::max_element(ab.distance.begin(), ab.distance.end()),
                         *std::max_element(ba.distance.begin(), ba.distance.end()));
  c.hausdorff95 = std::max(Percentile95(ab), Percentile95(ba));
  c.normalDeviationDegrees = (ab.weightedAngle + ba.weightedAngle) / (ab.area + ba.area);
  c.surfaceDice = (ab.withinTolerance + ba.withinTolerance) / (ab.area + ba.area);
  return c;
}

double RelativeDifference(double a, double b) { return a > 0.0 ? (b - a) / a : 0.0; }

/// An isotropic grid over both meshes' boxes (and a voxel more), with about 100k voxels in the
/// smaller volume.
FloatImage3Pointer CommonGrid(const SurfaceMesh& a, const SurfaceMesh& b, double smallerVolume)
{
  Vec3 lower(HUGE_VAL, HUGE_VAL, HUGE_VAL), upper(-HUGE_VAL, -HUGE_VAL, -HUGE_VAL);
  for (const SurfaceMesh* mesh : { &a, &b })
    for (const auto vh : mesh->vertices())
    {
      lower.minimize(mesh->point(vh));
      upper.maximize(mesh->point(vh));
    }
  const double voxel = std::cbrt(std::max(smallerVolume, 1e-12) / 1e5);
  auto grid = FloatImage3::New();
  FloatImage3::SizeType size;
  FloatImage3::PointType origin;
  FloatImage3::SpacingType spacing;
  for (unsigned d = 0; d < 3; ++d)
  {
    size[d] = static_cast<size_t>(std::ceil((upper[d] - lower[d]) / voxel)) + 3;
    origin[d] = lower[d] - voxel;
    spacing[d] = voxel;
  }
  if (static_cast<double>(size[0]) * size[1] * size[2] > 2e9)
    throw std::invalid_argument("Compare: the meshes lie too far apart for a common grid");
  grid->SetRegions(size);
  grid->SetOrigin(origin);
  grid->SetSpacing(spacing);
  grid->Allocate(true);
  return grid;
}

double MaskDice(const FloatImage3& a, const FloatImage3& b)
{
  const float* p = a.GetBufferPointer();
  const float* q = b.GetBufferPointer();
  const size_t count = a.GetLargestPossibleRegion().GetNumberOfPixels();
  size_t both = 0, sum = 0;
  for (size_t i = 0; i < count; ++i)
  {
    both += p[i] != 0.0f && q[i] != 0.0f;
    sum += (p[i] != 0.0f) + (q[i] != 0.0f);
  }
  return sum == 0 ? 1.0 : 2.0 * static_cast<double>(both) / static_cast<double>(sum);
}

/// The nonzero voxels as label 1, and their number.
FloatImage3Pointer Mask(const FloatImage3& labelmap, size_t& inside)
{
  auto mask = FloatImage3::New();
  mask->CopyInformation(&labelmap);
  mask->SetRegions(labelmap.GetLargestPossibleRegion());
  mask->Allocate();
  const float* in = labelmap.GetBufferPointer();
  float* out = mask->GetBufferPointer();
  inside = 0;
  for (size_t i = 0, n = labelmap.GetLargestPossibleRegion().GetNumberOfPixels(); i < n; ++i)
  {
    out[i] = in[i] != 0.0f ? 1.0f : 0.0f;
    inside += in[i] != 0.0f;
  }
  return mask;
}

} // namespace

double EnclosedVolume(const SurfaceMesh& mesh)
{
  double volume = 0.0;
  for (const auto fh : mesh.faces())
  {
    auto corner = mesh.cfv_iter(fh);
    const Vec3 a = mesh.point(*corner), b = mesh.point(*++corner), c = mesh.point(*++corner);
    volume += dot(a, b % c) / 6.0;
  }
  return volume;
}

SurfaceComparison CompareMeshes(const SurfaceMesh& a, const SurfaceMesh& b, double tolerance, double samplesPerMm2)
{
  CheckArguments(tolerance, samplesPerMm2);
  CheckMesh(a, "A");
  CheckMesh(b, "B");
  SurfaceComparison c = CompareSurfaces(a, b, tolerance, samplesPerMm2);
  c.volumeA = EnclosedVolume(a);
  c.volumeB = EnclosedVolume(b);
  c.volumeDifference = RelativeDifference(c.volumeA, c.volumeB);
  const FloatImage3Pointer grid = CommonGrid(a, b, std::min(std::abs(c.volumeA), std::abs(c.volumeB)));
  c.diceVoxelMm = grid->GetSpacing()[0];
  c.dice = MaskDice(*MeshToLabelmap(a, *grid), *MeshToLabelmap(b, *grid));
  return c;
}

SurfaceComparison CompareLabelmaps(const FloatImage3& a, const FloatImage3& b, double tolerance, double samplesPerMm2)
{
  CheckArguments(tolerance, samplesPerMm2);
  std::string difference;
  if (!SameImageGeometry(a, b, &difference))
    throw std::invalid_argument("Compare: the two labelmaps lie on different grids (" + difference + ")");
  size_t insideA = 0, insideB = 0;
  const FloatImage3Pointer maskA = Mask(a, insideA), maskB = Mask(b, insideB);
  if (insideA == 0 || insideB == 0)
    throw std::invalid_argument(std::string("Compare: labelmap ") + (insideA == 0 ? "A" : "B") + " has nothing inside");
  LabelmapSurfaceSettings voxelSurface;
  voxelSurface.smoothingIterations = 0;
  voxelSurface.targetFaces = 0;
  SurfaceComparison c = CompareSurfaces(LabelmapToMesh(*maskA, 1.0, voxelSurface).mesh,
                                        LabelmapToMesh(*maskB, 1.0, voxelSurface).mesh, tolerance, samplesPerMm2);
  const auto spacing = a.GetSpacing();
  const double voxelVolume = spacing[0] * spacing[1] * spacing[2];
  c.volumeA = static_cast<double>(insideA) * voxelVolume;
  c.volumeB = static_cast<double>(insideB) * voxelVolume;
  c.volumeDifference = RelativeDifference(c.volumeA, c.volumeB);
  c.dice = MaskDice(*maskA, *maskB);
  return c;
}

} // namespace meshseg
