#pragma once
// Meshes to labelmaps (for Dice, and for the tools that read labelmaps: docs/scripting-api.md): the
// voxels of a reference grid whose centres lie inside a closed mesh get the mesh's label value.
// In:  closed triangle meshes (mm, LPS), their label values, and the volume whose grid the
//      labelmap takes.
// Out: an image of that grid, 0 outside every mesh.
// Each mesh is taken into the grid's continuous index space (so any direction matrix works) and
// rasterised there by scanline parity along the I rows (the even-odd rule of VTK's
// vtkPolyDataToImageStencil, which this replaces: measured 12 times faster, docs/performance.md):
// each triangle gives the I position where it crosses each row (j, k) its projection covers, and
// a row's voxel centres between the first and second crossing, the third and fourth, ... are
// inside. A row through an edge or a corner of the projected triangles belongs to exactly one of
// the triangles that share it (the top-left rule of GPU rasterisers), so that no crossing is
// counted twice or missed. The cost follows the rows the mesh covers, not the grid. Where meshes
// overlap, the voxel takes the value of the mesh that comes last in the list.

#include "MeshSegAlgorithmsExport.h"
#include "MeshSegSurfaceMesh.h"
#include "MeshSegImageForward.h"

#include <vector>

namespace meshseg {

/// One mesh, value 1. Throws std::invalid_argument for a mesh that is not closed or has non-finite
/// points.
MESHSEGALGORITHMS_EXPORT FloatImage3Pointer MeshToLabelmap(const SurfaceMesh& mesh, const FloatImage3& reference);

/// Several meshes, mesh i with \p values[i] (finite, not 0). Throws std::invalid_argument, naming
/// the mesh by its place in the list, as MeshToLabelmap does, and for as many values as meshes not
/// given.
MESHSEGALGORITHMS_EXPORT FloatImage3Pointer MeshesToLabelmap(const std::vector<const SurfaceMesh*>& meshes,
                                                            const std::vector<double>& values,
                                                            const FloatImage3& reference);

} // namespace meshseg
