#pragma once
// The mesh optimisations as edits of a transaction (sec. 4.9 to 4.12, 4.15.3, 5.4.5): each
// computes on the transaction's mesh, keeps what it moved (or the refined or decimated mesh) in
// the transaction and returns its label; the commit path guards, verifies and commits it. The
// logic's Smooth, Subdivide, Decimate and Interpolate are these plus that one commit, each made
// with its record (the kind and parameters that are recorded and replayed).

#include "MeshSegDeformationArea.h"
#include "MeshSegLogicExport.h"
#include "MeshSegMeshTransaction.h"
#include "MeshSegOperation.h"
#include "MeshSegSmoothing.h"

#include <string>
#include <vector>

namespace meshseg {

struct OptimisationEdit
{
  std::string label;
  int moved = 0; ///< vertices moved (smoothing, interpolation)
  int steps = 0; ///< subdivision steps or decimation rounds
};

/// Smooths the given vertices, or the whole mesh when empty (sec. 4.12).
MESHSEGLOGIC_EXPORT OptimisationEdit SmoothEdit(MeshTransaction& transaction, MeshSmoother& smoother,
                                                SmoothingMethod method, int iterations, const std::vector<int>& vertices);
/// Adaptive sqrt(3) subdivision of the marked faces (sec. 4.10.2), with no faces the whole-mesh
/// criterion of sec. 4.15.3, with uniform one step of sec. 4.10.1.
MESHSEGLOGIC_EXPORT OptimisationEdit SubdivideEdit(MeshTransaction& transaction, const std::vector<int>& faces, bool uniform);
/// Decimation after Hussain et al. (sec. 4.11).
MESHSEGLOGIC_EXPORT OptimisationEdit DecimateEdit(MeshTransaction& transaction, double threshold);
/// Interpolation between slices (sec. 4.9).
MESHSEGLOGIC_EXPORT OptimisationEdit InterpolateEdit(MeshTransaction& transaction, DeformationAreaFinder& areaFinder,
                                                     int vertex, const std::vector<int>& samplingVertices);

/// The records of the four: their kind and parameters.
MESHSEGLOGIC_EXPORT OperationRecord SmoothRecord(SmoothingMethod method, int iterations, const std::vector<int>& vertices);
MESHSEGLOGIC_EXPORT OperationRecord SubdivideRecord(const std::vector<int>& faces, bool uniform);
MESHSEGLOGIC_EXPORT OperationRecord DecimateRecord(double threshold);
MESHSEGLOGIC_EXPORT OperationRecord InterpolateRecord(int vertex, const std::vector<int>& samplingVertices);

} // namespace meshseg
