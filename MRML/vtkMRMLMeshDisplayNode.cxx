#include "vtkMRMLMeshDisplayNode.h"

#include "MeshSegErrors.h"

#include <vtkObjectFactory.h>
#include <vtkXMLDataElement.h>

#include <cmath>
#include <stdexcept>
#include <string>

vtkStandardNewMacro(vtkMRMLMeshDisplayNode);

namespace {
bool InUnitInterval(double value) { return std::isfinite(value) && value >= 0.0 && value <= 1.0; }
} // namespace

void vtkMRMLMeshDisplayNode::SetColor(const std::array<double, 3>& rgb)
{
  for (double c : rgb)
    if (!InUnitInterval(c))
      throw std::invalid_argument("Mesh colour components must be in [0, 1]");
  if (rgb == this->Color)
    return;
  this->Color = rgb;
  this->Modified();
}

void vtkMRMLMeshDisplayNode::SetOpacity(double opacity)
{
  if (!InUnitInterval(opacity))
    throw std::invalid_argument("Mesh opacity must be in [0, 1], got " + std::to_string(opacity));
  if (opacity == this->Opacity)
    return;
  this->Opacity = opacity;
  this->Modified();
}

void vtkMRMLMeshDisplayNode::SetVisibility3D(bool visible)
{
  if (visible == this->Visibility3D)
    return;
  this->Visibility3D = visible;
  this->Modified();
}

void vtkMRMLMeshDisplayNode::SetVisibility2D(bool visible)
{
  if (visible == this->Visibility2D)
    return;
  this->Visibility2D = visible;
  this->Modified();
}

void vtkMRMLMeshDisplayNode::SetSliceIntersectionThickness(double pixels)
{
  if (!std::isfinite(pixels) || pixels <= 0.0 || pixels > 20.0)
    throw std::invalid_argument("Slice intersection thickness must be in (0, 20] pixels, got " +
                                std::to_string(pixels));
  if (pixels == this->SliceIntersectionThickness)
    return;
  this->SliceIntersectionThickness = pixels;
  this->Modified();
}

void vtkMRMLMeshDisplayNode::WriteXML(vtkXMLDataElement* element, const MeshSegSceneFileContext& context) const
{
  this->Superclass::WriteXML(element, context);
  element->SetVectorAttribute("color", 3, this->Color.data());
  element->SetDoubleAttribute("opacity", this->Opacity);
  element->SetIntAttribute("visibility3D", this->Visibility3D ? 1 : 0);
  element->SetIntAttribute("visibility2D", this->Visibility2D ? 1 : 0);
  element->SetDoubleAttribute("sliceIntersectionThickness", this->SliceIntersectionThickness);
}

void vtkMRMLMeshDisplayNode::ReadXML(const vtkXMLDataElement* constElement, const MeshSegSceneFileContext& context)
{
  auto* element = const_cast<vtkXMLDataElement*>(constElement);
  std::array<double, 3> color = this->Color;
  double opacity = this->Opacity, thickness = this->SliceIntersectionThickness;
  int visible3D = this->Visibility3D, visible2D = this->Visibility2D;
  ReadNumbersAttribute(element, "color", color.data(), 3);
  ReadNumberAttribute(element, "opacity", opacity);
  ReadNumberAttribute(element, "visibility3D", visible3D);
  ReadNumberAttribute(element, "visibility2D", visible2D);
  ReadNumberAttribute(element, "sliceIntersectionThickness", thickness);
  try
  {
    vtkMRMLMeshSegNodeModifyBlocker blocker(this);
    this->SetColor(color);
    this->SetOpacity(opacity);
    this->SetSliceIntersectionThickness(thickness);
  }
  catch (const std::invalid_argument& error)
  {
    throw meshseg::DataError(std::string("Mesh display element: ") + error.what());
  }
  this->Superclass::ReadXML(element, context);
  this->Visibility3D = visible3D != 0;
  this->Visibility2D = visible2D != 0;
}
