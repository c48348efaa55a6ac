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
  std::vector<double> curvature;
  std::vector<int> sharp;
  while (result.passes < settings.maxPasses)
  {
    CurvatureNormalMagnitudes(mesh, area, curvature);
    sharp.clear();
    for (size_t i = 0; i < area.size(); ++i)
      if (curvature[i] > settings.curvatureThreshold)
        sharp.push_back(area[i]);
    if (sharp.empty())
      break;
    for (int v : smoother.Smooth(mesh, SmoothingMethod::RecursiveUmbrella, 1, sharp))
      if (!movedOnce[v])
      {
        movedOnce[v] = 1;
        result.moved.push_back(v);
      }
    ++result.passes;
  }
  return result;
}

} // namespace meshseg
