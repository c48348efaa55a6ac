#pragma once
// The 2D cut's index (MeshSegSliceCut.h) kept per slice axis while a mesh node's topology and the
// slice geometry stay the same: a drag's moves update it for the vertices they moved instead of
// rebuilding it; a change by someone else than the logic (a new points version) rebuilds it.

#include "MeshSegLogicExport.h"
#include "MeshSegSliceCut.h"
#include "MeshSegSlicePlane.h"

#include <array>
#include <memory>
#include <string>
#include <vector>

class vtkMRMLMeshNode;

namespace meshseg {

class MESHSEGLOGIC_EXPORT CutterCache
{
public:
  CutterCache();
  ~CutterCache();
  /// The cutter of the mesh for slices of this axis and plane orientation, up to date.
  SliceCutter& CutterFor(vtkMRMLMeshNode* mesh, int axis, const SlicePlane& plane);
  /// Tells the mesh node (its one event) and the cutters in sync with it which vertices moved.
  void VerticesMoved(vtkMRMLMeshNode* mesh, const std::vector<int>& vertices);
  /// The same for the patch's moved vertices (built for the mesh's topology).
  void VerticesMoved(vtkMRMLMeshNode* mesh, const VertexPatch& patch);
  void Clear();

private:
  struct Entry;
  std::array<std::unique_ptr<Entry>, 3> Entries; // one per slice axis
  VertexPatchBuilder PatchBuilder;               // for VerticesMoved(mesh, vertices)
  VertexPatch Patch;
};

} // namespace meshseg
