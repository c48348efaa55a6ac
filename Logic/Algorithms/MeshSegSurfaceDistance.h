#pragma once
// Distances between two surfaces, measured from the vertices of each to the other's triangles
// (the closest point on the surface, not the closest vertex).
// In:  two meshes in the same space (mm). Out: the symmetric Hausdorff distance (the larger of
// the two one-sided maxima) and the mean of all vertex distances, both ways.

#include "MeshSegAlgorithmsExport.h"
#include "MeshSegSurfaceMesh.h"

#include <vector>

namespace meshseg {

/// Distance of each vertex of \p from to the surface \p to, in vertex order. Throws
/// std::invalid_argument when \p to has no faces.
MESHSEGALGORITHMS_EXPORT std::vector<double> VertexToSurfaceDistances(const SurfaceMesh& from, const SurfaceMesh& to);

struct SurfaceDistance
{
  double hausdorff = 0.0;
  double mean = 0.0;
};

MESHSEGALGORITHMS_EXPORT SurfaceDistance MeasureSurfaceDistance(const SurfaceMesh& a, const SurfaceMesh& b);

} // namespace meshseg
