#include "MeshSegSurfaceDistance.h"

#include "MeshSegPolyDataConversion.h"

#include <vtkGenericCell.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkStaticCellLocator.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace meshseg {

std::vector<double> VertexToSurfaceDistances(const SurfaceMesh& from, const SurfaceMesh& to)
{
  if (to.n_faces() == 0)
    throw std::invalid_argument("Surface distance: the target mesh has no faces");
  vtkSmartPointer<vtkPolyData> surface = SurfaceMeshToPolyData(to);
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(surface);
  locator->BuildLocator();
  vtkNew<vtkGenericCell> cell;
  std::vector<double> distances;
  distances.reserve(from.n_vertices());
  for (const auto vh : from.vertices())
  {
    double point[3] = { from.point(vh)[0], from.point(vh)[1], from.point(vh)[2] };
    double closest[3], squared = 0.0;
    vtkIdType cellId;
    int subId;
    locator->FindClosestPoint(point, closest, cell, cellId, subId, squared);
    distances.push_back(std::sqrt(squared));
  }
  return distances;
}

SurfaceDistance MeasureSurfaceDistance(const SurfaceMesh& a, const SurfaceMesh& b)
{
  const std::vector<double> ab = VertexToSurfaceDistances(a, b), ba = VertexToSurfaceDistances(b, a);
  SurfaceDistance d;
  double sum = 0.0;
  for (double x : ab)
    sum += x;
  for (double x : ba)
    sum += x;
  d.mean = ab.size() + ba.size() > 0 ? sum / double(ab.size() + ba.size()) : 0.0;
  d.hausdorff = std::max(ab.empty() ? 0.0 : *std::max_element(ab.begin(), ab.end()),
                         ba.empty() ? 0.0 : *std::max_element(ba.begin(), ba.end()));
  return d;
}

} // namespace meshseg
