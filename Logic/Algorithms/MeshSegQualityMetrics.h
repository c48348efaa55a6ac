#pragma once
// The mesh-quality figures of the thesis' evaluation (sec. 6.2.3, the intrinsic PolyMeCo
// figures), per vertex or per triangle, and summarised as median, mean, 95th percentile and max.
//
// - Smoothness (mm): the distance of each vertex to the centroid of its one-ring.
// - Gaussian curvature (1/mm^2), Meyer et al.'s angle defect: K = (2 pi - sum of the angles at
//   the vertex) / A_mixed, signed.
// - Mean curvature (1/mm), Meyer et al.: H = (1/2) (Kn . n) with the mean curvature normal
//   Kn = 1/(2 A_mixed) sum_j (cot alpha_j + cot beta_j)(v_i - v_j) and the vertex normal n, signed
//   (positive where the surface is convex for outward normals: 1/R on a sphere).
// - Triangle quality (degrees): the smallest angle of each triangle (60 is equilateral).
// A_mixed is the mixed Voronoi area (Voronoi inside non-obtuse triangles, half or a quarter of an
// obtuse triangle). The three vertex figures leave out the border vertices of an open mesh, where
// the one-ring does not close; a triangle of zero area has minimum angle 0.

#include "MeshSegAlgorithmsExport.h"
#include "MeshSegSurfaceMesh.h"

#include <vector>

namespace meshseg {

struct Summary
{
  double median = 0.0, mean = 0.0, p95 = 0.0, max = 0.0;
  size_t count = 0;
};

/// Median, mean, 95th percentile (linear interpolation between ranks) and max; zeros when empty.
MESHSEGALGORITHMS_EXPORT Summary Summarise(std::vector<double> values);

struct MeshQuality
{
  Summary smoothness;        ///< mm
  Summary gaussianCurvature; ///< 1/mm^2
  Summary meanCurvature;     ///< 1/mm
  Summary minAngleDegrees;   ///< degrees
};

/// Per-vertex values of the interior vertices, in vertex order (border vertices left out).
MESHSEGALGORITHMS_EXPORT std::vector<double> VertexSmoothness(const SurfaceMesh& mesh);
MESHSEGALGORITHMS_EXPORT std::vector<double> GaussianCurvatures(const SurfaceMesh& mesh);
/// \pre vertex normals up to date (for the sign).
MESHSEGALGORITHMS_EXPORT std::vector<double> MeanCurvatures(const SurfaceMesh& mesh);
MESHSEGALGORITHMS_EXPORT std::vector<double> MinimumAnglesDegrees(const SurfaceMesh& mesh);

/// All four summaries. \pre vertex normals up to date.
MESHSEGALGORITHMS_EXPORT MeshQuality MeasureQuality(const SurfaceMesh& mesh);

} // namespace meshseg
