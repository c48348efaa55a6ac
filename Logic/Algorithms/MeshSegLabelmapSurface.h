#pragma once
// Labelmap to mesh (beyond the thesis, whose meshes start as spheres or files: a labelmap from an
// automatic method or from another tool, to be corrected by deformation): the surface of one
// label's voxels, handed back as a valid segmentation.
//
// 1. The label's voxels in their box, padded by one voxel of background on every side, so that a
//    label touching the volume's border is closed there.
// 2. VTK's discrete flying edges (vtkDiscreteFlyingEdges3D) at the label, in index space: a
//    closed, manifold surface through the midpoints between inside and outside voxel centres,
//    one closed part per connected component, holes through the structure kept.
// 3. Into physical (LPS) space by the labelmap's geometry (origin + direction * spacing * index),
//    so that any direction matrix and anisotropic voxels work.
// 4. Constrained smoothing: iterations of the recursive umbrella (sec. 4.12, eq. 4.26 to 4.28),
//    after each of which every vertex is held within `constraint` voxels of its voxel-surface
//    position along each index axis: the staircase goes, the surface stays between the voxel
//    centres it separates (a constraint below 0.5 keeps every vertex short of them).
// 5. Self-intersections of the smoothing repaired: the vertices of intersecting triangles are
//    drawn halfway back to their voxel-surface positions, until none is left (the voxel surface
//    itself has none).
// 6. Decimation after Hussain et al. (sec. 4.11) with a rising threshold, while the mesh has more
//    than the target number of faces; a step that would make the mesh intersect itself is not
//    taken.
// 7. Checked: closed, manifold, finite, no self-intersection; otherwise an error, never a broken
//    mesh.
//
// In:  a labelmap (any pixel values; the label's voxels are those equal to it) and settings.
// Out: the mesh (mm, LPS) with its normals, and what the steps did.

#include "MeshSegAlgorithmsExport.h"
#include "MeshSegImageForward.h"
#include "MeshSegSurfaceMesh.h"

#include <cstddef>
#include <utility>
#include <vector>

namespace meshseg {

struct LabelmapSurfaceSettings
{
  int targetFaces = 20000;       ///< decimate while above (0: keep every face)
  double targetEdgeMm = 0.0;     ///< when > 0: the target is the faces of this mean edge length instead
  int smoothingIterations = 10;  ///< recursive umbrella iterations (0: the voxel surface)
  double constraint = 0.3;       ///< voxels along each index axis, in [0, 1] (docs/segmentations.md)
};

struct LabelmapSurface
{
  SurfaceMesh mesh;
  size_t voxels = 0;                  ///< of the label
  int components = 0;                 ///< closed parts of the mesh
  size_t facesOfVoxelSurface = 0;     ///< before the decimation
  size_t verticesPulledBack = 0;      ///< by the self-intersection repair
  int decimationSteps = 0;
};

/// Throws std::invalid_argument for settings out of range or a label with no voxel (naming it),
/// std::runtime_error when the result cannot be made valid.
MESHSEGALGORITHMS_EXPORT LabelmapSurface LabelmapToMesh(const FloatImage3& labelmap, double label,
                                                       const LabelmapSurfaceSettings& settings = {});

/// Every label present, ascending, each as LabelmapToMesh makes it, the labelmap read once for all
/// of them. Throws as LabelmapToMesh does, and std::invalid_argument for a voxel that is not finite.
MESHSEGALGORITHMS_EXPORT std::vector<std::pair<double, LabelmapSurface>> LabelmapToMeshes(
  const FloatImage3& labelmap, const LabelmapSurfaceSettings& settings = {});

/// The labels present: the distinct non-zero values, ascending. Throws std::invalid_argument for
/// a value that is not finite.
MESHSEGALGORITHMS_EXPORT std::vector<double> LabelsPresent(const FloatImage3& labelmap);

} // namespace meshseg
