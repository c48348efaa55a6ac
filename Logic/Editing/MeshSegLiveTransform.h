#pragma once
// A transformation that follows the mouse (sec. 5.4.2: the mesh transforms with the mouse motion,
// the release ends the step). The mesh node is locked meanwhile and every update is computed from
// the state at the press, as the committed step will be (MeshSegTransformRecords.h).

#include "MeshSegLogicExport.h"
#include "MeshSegSurfaceMesh.h"

#include <stdexcept>
#include <string>
#include <vector>

class vtkMRMLMeshNode;

namespace meshseg {

using Vec3 = OpenMesh::Vec3d;

class MESHSEGLOGIC_EXPORT LiveTransform
{
public:
  /// Locks the mesh. Throws std::invalid_argument, before anything changes, unless \p mode is
  /// "translate", "rotate" or "scale", \p press is finite and \p viewNormal finite and not zero.
  LiveTransform(vtkMRMLMeshNode* mesh, const std::string& mode, const Vec3& press, const Vec3& viewNormal);
  /// The mesh as the transformation from the press to \p current makes it. Throws for a \p current
  /// that is not finite and for numbers the transformation refuses (a scale factor <= 0), keeping
  /// the last state.
  void Update(const Vec3& current);
  /// Back to the press state, unlocked.
  void Cancel();

  vtkMRMLMeshNode* Mesh() const { return this->Node; }
  const std::string& Mode() const { return this->TransformMode; }
  const Vec3& Press() const { return this->PressPosition; }
  const Vec3& Current() const { return this->CurrentPosition; }
  const Vec3& ViewNormal() const { return this->Normal; }

private:
  void RestorePressState();
  vtkMRMLMeshNode* Node;
  std::string TransformMode;
  Vec3 PressPosition, CurrentPosition, Normal;
  Vec3 Centre, Extent;                  // of the mesh at the press
  std::vector<SurfaceMesh::Point> Before; // every vertex at the press
};

} // namespace meshseg
