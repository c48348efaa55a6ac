#pragma once
// The normals method's direction field smoothed over the deformation area (sec. 4.7.2; the
// smoothing is beyond the thesis, docs/deformation.md): s sweeps of the lazy average
// f <- (f + W f) / 2, W the mean over a vertex' area neighbours (a vertex without any keeps its
// value).
//
// Applied not sweep by sweep but as the Chebyshev expansion of the sweeps in W, which is exact,
//   ((1 + x) / 2)^s = sum over j = -s..s of C(2s, s + j) / 4^s T_|j|(x),
// truncated where the binomial tail is below 1e-7 (Sachdeva and Vishnoi, "Faster algorithms via
// approximation theory", 2014, ch. 3): 100 sweeps take 38 products with W. W's eigenvalues are
// real and in [-1, 1] (a random walk), so the result differs from the sweeps by at most the tail
// in W's degree-weighted norm; the test measures it against the sweeps.

#include "MeshSegAlgorithmsExport.h"
#include "MeshSegSurfaceMesh.h"

#include <vector>

namespace meshseg {

/// \p neighbourStart and \p neighbours: vertex i's neighbours are neighbours[neighbourStart[i]] up
/// to neighbours[neighbourStart[i + 1]] (exclusive), indices into \p field.
MESHSEGALGORITHMS_EXPORT void LazyAverageSweeps(const std::vector<int>& neighbourStart, const std::vector<int>& neighbours,
                                                int sweeps, std::vector<Vec3>& field);

} // namespace meshseg
