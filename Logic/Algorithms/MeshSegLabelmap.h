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
// overlap in one labelmap, the voxel takes the value of the mesh that comes last in the list; in
// layers (3D Slicer's segmentation file) overlapping meshes go into different layers.

#include "MeshSegAlgorithmsExport.h"
#include "MeshSegSurfaceMesh.h"
#include "MeshSegImageForward.h"

#include <array>
#include <vector>

namespace meshseg {

/// Voxels of one I row inside a mesh: row = k * (J size) + j, voxels first..last (inclusive).
struct VoxelRun
{
  long long row;
  long long first, last;
};

/// The voxels of \p grid whose centres lie inside \p mesh, by row. Throws as MeshToLabelmap does.
MESHSEGALGORITHMS_EXPORT std::vector<VoxelRun> InsideVoxelRuns(const SurfaceMesh& mesh, const FloatImage3& grid);

struct LayeredLabelmap
{
  std::vector<FloatImage3Pointer> layers;       ///< at least one, each on the reference's grid
  std::vector<int> layerOfMesh;                 ///< per mesh
  std::vector<std::array<int, 6>> extentOfMesh; ///< per mesh: minI maxI minJ maxJ minK maxK (max < min: no voxel)
};

/// One mesh, value 1. Throws std::invalid_argument for a mesh that is not closed or has non-finite
/// points.
MESHSEGALGORITHMS_EXPORT FloatImage3Pointer MeshToLabelmap(const SurfaceMesh& mesh, const FloatImage3& reference);

/// Several meshes, mesh i with \p values[i] (finite, not 0). Throws std::invalid_argument, naming
/// the mesh by its place in the list, as MeshToLabelmap does, and for as many values as meshes not
/// given.
MESHSEGALGORITHMS_EXPORT FloatImage3Pointer MeshesToLabelmap(const std::vector<const SurfaceMesh*>& meshes,
                                                            const std::vector<double>& values,
                                                            const FloatImage3& reference);

/// Voxel runs (one list per segment, on \p reference's grid; InsideVoxelRuns of each mesh) in as
/// few layers as keep them apart (3D Slicer's segmentation file): segment i, in list order, goes
/// into the first layer where none of its voxels is taken and no segment has \p values[i], else
/// into a new layer. Throws std::invalid_argument for a run outside the grid or a value 0.
MESHSEGALGORITHMS_EXPORT LayeredLabelmap RunsToLayers(const std::vector<std::vector<VoxelRun>>& runs,
                                                     const std::vector<double>& values,
                                                     const FloatImage3& reference);

/// Voxel runs into one labelmap, segment i with values[i], the later segment winning.
MESHSEGALGORITHMS_EXPORT FloatImage3Pointer RunsToLabelmap(const std::vector<std::vector<VoxelRun>>& runs,
                                                          const std::vector<double>& values,
                                                          const FloatImage3& reference);

} // namespace meshseg
