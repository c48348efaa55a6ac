#pragma once
// Recorded operations replayed through a logic (MeshSegOperation.h's OperationTarget): on its
// active mesh, the same drag in the same slice and the recorded numbers of a transformation or an
// optimisation. The propagation's replay on an item derives from it (MeshSegPropagation.cxx).

#include "MeshSegLogicExport.h"
#include "MeshSegOperation.h"

class vtkSlicerMeshSegmentationLogic;

namespace meshseg {

class MESHSEGLOGIC_EXPORT LogicReplay : public OperationTarget
{
public:
  explicit LogicReplay(vtkSlicerMeshSegmentationLogic& logic) : Logic(logic) {}
  std::string Deform(const OperationRecord& record) override;
  std::string Translate(const Point& vector) override;
  std::string Rotate(const Point& axis, double angleDegrees, const std::optional<Point>& centre) override;
  std::string Scale(double factor, const std::optional<Point>& centre) override;
  std::string Smooth(const std::string& method, int iterations, const std::vector<int>& vertices) override;
  std::string Subdivide(const std::vector<int>& faces, bool uniform) override;
  std::string Decimate(double threshold) override;
  std::string Interpolate(int vertex, const std::vector<int>& samplingVertices) override;
  std::string DeformToOutline(const OperationRecord& record) override;

protected:
  vtkSlicerMeshSegmentationLogic& Logic;
};

} // namespace meshseg
