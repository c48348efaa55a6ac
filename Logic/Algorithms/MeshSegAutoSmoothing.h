#pragma once
// Automatic smoothing after a deformation's release (sec. 4.15.1, alg. 4.18): the vertices of
// the deformation area whose curvature normal (eq. 4.32, in 1/mm; see MeshSegCurvature.h) exceeds
// the threshold are smoothed once with the recursive umbrella (eq. 4.27); the curvature is
// measured again and the step repeated until no vertex exceeds it, or for at most 10 passes (a
// vertex at the area's border may never get below it, since its outside neighbours stay).
//
// In:  the mesh as dropped (after Sticky Edges), the deformation area's vertices.
// Out: how many passes ran (0: the area was smooth enough) and every vertex they moved.

#include "MeshSegAlgorithmsExport.h"
#include "MeshSegSmoothing.h"

#include <vector>

namespace meshseg {

struct AutoSmoothingSettings
{
  double curvatureThreshold = 0.3; ///< 1/mm, table 6.3
  int maxPasses = 10;              ///< sec. 4.15.1
};

struct AutoSmoothingResult
{
  int passes = 0;
  std::vector<int> moved; ///< each vertex once
};

/// Throws std::invalid_argument for a threshold that is not positive and finite or maxPasses < 1.
MESHSEGALGORITHMS_EXPORT AutoSmoothingResult SmoothSharpVertices(SurfaceMesh& mesh, const std::vector<int>& area,
                                                                 const AutoSmoothingSettings& settings,
                                                                 MeshSmoother& smoother);

} // namespace meshseg
