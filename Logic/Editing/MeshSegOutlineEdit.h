#pragma once
// The outline deformation (MeshSegOutlineDeformation.h) as an edit of a transaction, for the
// logic's DeformToOutline and a 4D item's replay (MeshSegItemEditor.h): match the drawn points
// with the slice's cut, spread the motion, keep what moved in the transaction and name the step.
// The commit path guards it (the moved vertices scaled back until none intersect), verifies and
// commits it.

#include "MeshSegDeformationArea.h"
#include "MeshSegLogicExport.h"
#include "MeshSegMeshTransaction.h"
#include "MeshSegOperation.h"
#include "MeshSegSliceCut.h"
#include "MeshSegSlicePlane.h"

namespace meshseg {

struct OutlineEditResult
{
  int matched = 0;          ///< cut points that follow the line
  int constrained = 0;      ///< vertices held by the cut
  int moved = 0;
  double largestMove = 0.0; ///< mm, of a cut point
};

/// The record's outline (slice, points, closed, attenuation, strength; a kernel size <= 0 is
/// chosen here by AutoOutlineKernelSize for the largest move, and written into the record, so that a
/// replay does the same) on the transaction's mesh, whose cut with \p plane is \p cut. Sets the
/// record's label ("Outline (closed, 40 points, k=3.2 mm) at axial slice 12"). Throws what
/// MatchOutline and SpreadOutlineMotion throw.
MESHSEGLOGIC_EXPORT OutlineEditResult OutlineEdit(MeshTransaction& transaction, const SliceCut& cut, const SlicePlane& plane,
                                                  OperationRecord& record, DeformationAreaFinder& finder);

} // namespace meshseg
