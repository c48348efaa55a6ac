#pragma once
// Two segmentations compared (sec. 6.2.3, and what segmentation challenges report): surface
// distances both ways, the normals' deviation, the normalised surface Dice at a tolerance, and
// Dice and the volume difference.
//
// Surfaces are sampled, not taken at their vertices: each triangle of area A is cut into k^2
// triangles of equal area (k = ceil(sqrt(A * density)), at least 1) and sampled at their
// centroids, each sample weighted by its area, so that a coarse and a fine mesh of one shape
// measure the same. Each sample's distance is to the closest point of the other surface (VTK's
// vtkStaticCellLocator), its normal deviation the angle between its triangle's normal and the
// other surface's normal there (where the closest point lies on an edge or a corner, the nearest
// in angle of the triangles that meet there).
// - mean A->B, B->A: the area-weighted mean distances; average symmetric surface distance: both
//   sets together;
// - Hausdorff: the largest distance either way; HD95: the larger of the two directed area-weighted
//   95th percentiles;
// - normalised surface Dice at tolerance t (Nikolov et al. 2021): the area of each surface within
//   t of the other (within 1e-9 mm more, the rounding of a closest-point query), over both areas;
// - Dice: of meshes, on an isotropic grid over both boxes whose voxel is stated (about 100k voxels
//   in the smaller volume); of labelmaps, on their voxels (nonzero = inside, one grid);
// - volumes: of meshes by the divergence theorem (exact), of labelmaps voxels times voxel volume.
// The surface of a labelmap is its voxel surface (MeshSegLabelmapSurface.h, no smoothing).

#include "MeshSegAlgorithmsExport.h"
#include "MeshSegImageForward.h"
#include "MeshSegSurfaceMesh.h"

#include <cstddef>

namespace meshseg {

constexpr double DefaultSamplesPerMm2 = 16.0; // a sample per 0.25 mm x 0.25 mm at least

struct SurfaceComparison
{
  double meanAToB = 0.0, meanBToA = 0.0, averageSymmetric = 0.0; ///< mm
  double hausdorff = 0.0, hausdorff95 = 0.0;                    ///< mm
  double normalDeviationDegrees = 0.0;                           ///< area-weighted mean, both ways
  double tolerance = 0.0, surfaceDice = 0.0;
  double dice = 0.0;
  double volumeA = 0.0, volumeB = 0.0;                           ///< mm^3
  double volumeDifference = 0.0;                                 ///< (B - A) / A
  size_t samplesA = 0, samplesB = 0;
  double samplesPerMm2 = 0.0;
  double diceVoxelMm = 0.0; ///< edge of the grid's voxel the meshes' Dice was counted on (labelmaps: 0, their own)
};

/// Two closed meshes in one space (mm). Throws std::invalid_argument for a mesh that is not closed
/// or has no faces, a tolerance < 0 or a density <= 0.
MESHSEGALGORITHMS_EXPORT SurfaceComparison CompareMeshes(const SurfaceMesh& a, const SurfaceMesh& b,
                                                        double tolerance = 1.0,
                                                        double samplesPerMm2 = DefaultSamplesPerMm2);

/// Two labelmaps of one grid (nonzero = inside). Throws std::invalid_argument for grids that differ
/// or a labelmap with nothing inside.
MESHSEGALGORITHMS_EXPORT SurfaceComparison CompareLabelmaps(const FloatImage3& a, const FloatImage3& b,
                                                           double tolerance = 1.0,
                                                           double samplesPerMm2 = DefaultSamplesPerMm2);

/// The volume inside a closed mesh, mm^3 (the divergence theorem; negative when it is inside out).
MESHSEGALGORITHMS_EXPORT double EnclosedVolume(const SurfaceMesh& mesh);

} // namespace meshseg
