#pragma once
// Display properties of a mesh node: colour, opacity, 3D and 2D (slice intersection) visibility
// and the line thickness of the slice intersection.

#include "vtkMRMLMeshSegNode.h"

#include <array>

class MESHSEGMRML_EXPORT vtkMRMLMeshDisplayNode : public vtkMRMLMeshSegNode
{
public:
  static vtkMRMLMeshDisplayNode* New();
  vtkTypeMacro(vtkMRMLMeshDisplayNode, vtkMRMLMeshSegNode);
  const char* GetNodeTagName() const override { return "MeshDisplay"; }
  vtkMRMLMeshSegNode* CreateNodeInstance() const override { return vtkMRMLMeshDisplayNode::New(); }

  /// RGB, each in [0, 1]; throws std::invalid_argument otherwise.
  void SetColor(const std::array<double, 3>& rgb);
  const std::array<double, 3>& GetColor() const { return this->Color; }
  /// In [0, 1].
  void SetOpacity(double opacity);
  double GetOpacity() const { return this->Opacity; }
  void SetVisibility3D(bool visible);
  bool GetVisibility3D() const { return this->Visibility3D; }
  void SetVisibility2D(bool visible);
  bool GetVisibility2D() const { return this->Visibility2D; }
  /// Line width of the slice intersection in screen pixels, in (0, 20].
  void SetSliceIntersectionThickness(double pixels);
  double GetSliceIntersectionThickness() const { return this->SliceIntersectionThickness; }

  void WriteXML(vtkXMLDataElement* element, const MeshSegSceneFileContext& context) const override;
  void ReadXML(const vtkXMLDataElement* element, const MeshSegSceneFileContext& context) override;

protected:
  vtkMRMLMeshDisplayNode() = default;
  ~vtkMRMLMeshDisplayNode() override = default;

private:
  std::array<double, 3> Color{ { 1.0, 0.3, 0.75 } }; // the thesis' pink of the cut (figure 5.9); the area is yellow
  double Opacity = 1.0;
  bool Visibility3D = true;
  bool Visibility2D = true;
  double SliceIntersectionThickness = 2.0;
};
