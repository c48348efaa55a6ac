#pragma once
// The start mesh (sec. 6.2.2): an icosphere. The icosahedron is subdivided `subdivisions` times,
// each triangle into four, and the new vertices are pushed onto the sphere.
// In:  centre (mm), radius (mm, > 0), subdivisions in [0, 8].
// Out: a closed manifold genus-0 mesh, outward normals, 20 * 4^L triangles and 10 * 4^L + 2
//      vertices (L = 5: the thesis' 20480 triangles and 10242 vertices).
// Throws std::invalid_argument for a radius that is not positive and finite, or L out of range.

#include "MeshSegAlgorithmsExport.h"
#include "MeshSegSurfaceMesh.h"

#include <array>

namespace meshseg {

MESHSEGALGORITHMS_EXPORT SurfaceMesh MakeIcosphere(const std::array<double, 3>& center, double radius, int subdivisions);

} // namespace meshseg
