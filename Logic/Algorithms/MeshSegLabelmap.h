#pragma once
// Mesh to labelmap (for Dice and for tools that read labelmaps, docs/scripting-api.md): the voxels of a
// reference grid whose centres lie inside a closed mesh get 1, the others 0.
// In:  a closed triangle mesh (mm, LPS) and the volume whose grid the labelmap takes.
// Out: an image of that grid (values 0 and 1), to be written as unsigned char.
// The mesh is taken into the grid's continuous index space (so any direction matrix works) and
// rasterised there by VTK's vtkPolyDataToImageStencil (even-odd rule along the I rows).

#include "MeshSegAlgorithmsExport.h"
#include "MeshSegSurfaceMesh.h"
#include "MeshSegImageForward.h"

namespace meshseg {

/// Throws std::invalid_argument for a mesh that is not closed or has non-finite points.
MESHSEGALGORITHMS_EXPORT FloatImage3Pointer MeshToLabelmap(const SurfaceMesh& mesh, const FloatImage3& reference);

} // namespace meshseg
