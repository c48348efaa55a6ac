#pragma once
// The kernel size a deformation gets when the user leaves it to the tool ("auto"; beyond the
// thesis, whose user sets k on the slider, sec. 5.4.3): a kernel that fits the structure. Its
// size is the mesh's thickness scale 3V/A (the radius of a sphere; 1.5 times the half-thickness
// of a slab, the radius of a rod), so that on a thin structure the area does not reach round the
// rim onto the opposite wall, and on a large one a drag moves a patch that suits it.
//
//   k = clamp(2.5 * drag length, 0.35 * R, R),  R = 3V / A,  and at least 3 median edge lengths
//
// Twice the drag is the least kernel that keeps the Gaussian attenuation's step injective
// (MeshSegAttenuation.h, InjectiveStepLength: k / 3 * sqrt(e) = 0.55 k). Without a drag (a
// slider, or a press whose drop is not known yet: the thesis fixes k during a drag, sec. 5.4.3)
// the drag length is taken as 0.2 R, a typical correction, which gives k = 0.5 R.
//
// An outline (MeshSegOutlineDeformation.h) holds a whole loop of the cut, not a point: its kernel
// is how far above and below the slice the surface follows: k = clamp(2 * largest move, 0.35 R,
// 2 R). Twice the move keeps the step injective (1.8 would be the limit); the reach of 2 R was
// measured on the real MRI's structures (docs/evaluation.md: the mean Dice after 20 interactions
// of the five small structures, one seed, 0.77 with reach R or 4 R and 2.5 times the move, 0.81
// with 2 R and twice the move): with R the surface beyond the slice folded over the moved loop
// and the guard took the outline back, with 4 R an outline moved parts that were right already.

#include "MeshSegAlgorithmsExport.h"
#include "MeshSegSurfaceMesh.h"

#include <optional>

namespace meshseg {

struct MeshSizeScale
{
  double volume = 0.0;    ///< mm^3, enclosed
  double area = 0.0;      ///< mm^2
  double thickness = 0.0; ///< R = 3V / A, mm
  double medianEdge = 0.0; ///< mm
};

/// Throws std::invalid_argument for a mesh with no faces, or one that encloses no volume (open,
/// inside out or flat).
MESHSEGALGORITHMS_EXPORT MeshSizeScale MeasureMeshSizeScale(const SurfaceMesh& mesh);

/// The rule above for this mesh; \p dragLength in mm (>= 0) when known.
MESHSEGALGORITHMS_EXPORT double AutoKernelSize(const MeshSizeScale& size, std::optional<double> dragLength = std::nullopt);
MESHSEGALGORITHMS_EXPORT double AutoKernelSize(const SurfaceMesh& mesh, std::optional<double> dragLength = std::nullopt);
/// The outline's rule; \p largestMove in mm (>= 0).
MESHSEGALGORITHMS_EXPORT double AutoOutlineKernelSize(const SurfaceMesh& mesh, double largestMove);

} // namespace meshseg
