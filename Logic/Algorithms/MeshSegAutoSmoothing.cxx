#include "MeshSegAutoSmoothing.h"

#include "MeshSegCurvature.h"

#include <cmath>
#include <stdexcept>

namespace meshseg {

AutoSmoothingResult SmoothSharpVertices(SurfaceMesh& mesh, const std::vector<int>& area,
                                        const AutoSmoothingSettings& settings, MeshSmoother& smoother)
{
  if (!(settings.curvatureThreshold > 0.0) || !std::isfinite(settings.curvatureThreshold))
    throw std::invalid_argument("The curvature threshold must be positive, got " +
                                std::to_string(settings.curvatureThreshold));
  if (settings.maxPasses < 1)
    throw std::invalid_argument("The number of smoothing passes must be at least 1, got " +
                                std::to_string(settings.maxPasses));
  AutoSmoothingResult result;
  std::vector<char> movedOnce(mesh.n_vertices(), 0);
  std::vector<int> slot(mesh.n_vertices(), -1); // the area's vertices: their index in it
  for (size_t i = 0; i < area.size(); ++i)
    slot[area[i]] = static_cast<int>(i);
  std::vector<double> curvature;
  CurvatureNormalMagnitudes(mesh, area, curvature);
  std::vector<int> sharp, stale;
  std::vector<char> isStale(area.size(), 0);
  while (result.passes < settings.maxPasses)
  {
    sharp.clear();
    for (size_t i = 0; i < area.size(); ++i)
      if (curvature[i] > settings.curvatureThreshold)
        sharp.push_back(area[i]);
    if (sharp.empty())
      break;
    // A vertex's curvature normal depends on it and its one ring: measured again only where a
    // smoothed vertex is one of those.
    stale.clear();
    auto markStale = [&](int v) {
      const int i = slot[v];
      if (i >= 0 && !isStale[i])
      {
        isStale[i] = 1;
        stale.push_back(i);
      }
    };
    for (int v : smoother.Smooth(mesh, SmoothingMethod::RecursiveUmbrella, 1, sharp))
    {
      if (!movedOnce[v])
      {
        movedOnce[v] = 1;
        result.moved.push_back(v);
      }
      markStale(v);
      for (const auto neighbour : mesh.vv_range(SurfaceMesh::VertexHandle(v)))
        markStale(neighbour.idx());
    }
    for (int i : stale)
    {
      curvature[i] = CurvatureNormal(mesh, SurfaceMesh::VertexHandle(area[i])).norm();
      isStale[i] = 0;
    }
    ++result.passes;
  }
  return result;
}

} // namespace meshseg
