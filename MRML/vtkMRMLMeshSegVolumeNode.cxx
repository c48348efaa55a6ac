#include "vtkMRMLMeshSegVolumeNode.h"

#include "MeshSegImageGeometry.h"

#include "MeshSegErrors.h"
#include "MeshSegVolumeIO.h"

#include <itkImage.h>
#include <vtkObjectFactory.h>
#include <vtkXMLDataElement.h>

#include <cmath>
#include <filesystem>

vtkStandardNewMacro(vtkMRMLMeshSegVolumeNode);

vtkMRMLMeshSegVolumeNode::vtkMRMLMeshSegVolumeNode() = default;
vtkMRMLMeshSegVolumeNode::~vtkMRMLMeshSegVolumeNode() = default;

void vtkMRMLMeshSegVolumeNode::SetImage(ImageType* image)
{
  meshseg::ValidateImage(image, "volume '" + this->GetName() + "'");
  this->Image = image;
  this->Modified();
}

vtkMRMLMeshSegVolumeNode::ImageType* vtkMRMLMeshSegVolumeNode::GetImage() const { return this->Image.GetPointer(); }

bool vtkMRMLMeshSegVolumeNode::HasImage() const { return this->Image.IsNotNull(); }

void vtkMRMLMeshSegVolumeNode::SetOriginalComponentType(const std::string& itkComponentTypeName)
{
  if (!meshseg::IsWritableComponentType(itkComponentTypeName))
    throw std::invalid_argument("Unknown voxel component type '" + itkComponentTypeName + "'");
  this->OriginalComponentType = itkComponentTypeName;
  this->Modified();
}

void vtkMRMLMeshSegVolumeNode::RequireImage(const char* what) const
{
  if (!this->Image)
    throw std::logic_error(std::string(what) + ": volume '" + this->GetName() + "' has no image");
}

std::array<size_t, 3> vtkMRMLMeshSegVolumeNode::GetDimensions() const
{
  this->RequireImage("GetDimensions");
  const auto size = this->Image->GetLargestPossibleRegion().GetSize();
  return { size[0], size[1], size[2] };
}

vtkMRMLMeshSegVolumeNode::Vector3 vtkMRMLMeshSegVolumeNode::GetSpacing() const
{
  this->RequireImage("GetSpacing");
  const auto s = this->Image->GetSpacing();
  return { s[0], s[1], s[2] };
}

vtkMRMLMeshSegVolumeNode::Vector3 vtkMRMLMeshSegVolumeNode::GetOrigin() const
{
  this->RequireImage("GetOrigin");
  const auto o = this->Image->GetOrigin();
  return { o[0], o[1], o[2] };
}

vtkMRMLMeshSegVolumeNode::Matrix3 vtkMRMLMeshSegVolumeNode::GetDirection() const
{
  this->RequireImage("GetDirection");
  Matrix3 m;
  for (unsigned r = 0; r < 3; ++r)
    for (unsigned c = 0; c < 3; ++c)
      m[r][c] = this->Image->GetDirection()(r, c);
  return m;
}

vtkMRMLMeshSegVolumeNode::Vector3 vtkMRMLMeshSegVolumeNode::IndexToPhysical(const Vector3& index) const
{
  this->RequireImage("IndexToPhysical");
  itk::ContinuousIndex<double, 3> continuous;
  for (unsigned d = 0; d < 3; ++d)
    continuous[d] = index[d];
  itk::Point<double, 3> point;
  this->Image->TransformContinuousIndexToPhysicalPoint(continuous, point);
  return { point[0], point[1], point[2] };
}

vtkMRMLMeshSegVolumeNode::Vector3 vtkMRMLMeshSegVolumeNode::PhysicalToIndex(const Vector3& physical) const
{
  this->RequireImage("PhysicalToIndex");
  itk::Point<double, 3> point;
  for (unsigned d = 0; d < 3; ++d)
    point[d] = physical[d];
  itk::ContinuousIndex<double, 3> continuous;
  this->Image->TransformPhysicalPointToContinuousIndex(point, continuous);
  return { continuous[0], continuous[1], continuous[2] };
}

bool vtkMRMLMeshSegVolumeNode::HasSameGeometry(const vtkMRMLMeshSegVolumeNode* other, std::string* difference) const
{
  this->RequireImage("HasSameGeometry");
  other->RequireImage("HasSameGeometry");
  return meshseg::SameImageGeometry(*this->Image, *other->Image, difference);
}

void vtkMRMLMeshSegVolumeNode::WriteXML(vtkXMLDataElement* element, const MeshSegSceneFileContext& context) const
{
  this->RequireImage("WriteXML");
  this->Superclass::WriteXML(element, context);
  const std::string fileName = context.fileStem + "." + this->GetID() + context.generation + ".nrrd";
  meshseg::WriteVolume(this->Image, this->OriginalComponentType,
                       (std::filesystem::path(context.folder) / fileName).string());
  element->SetAttribute("fileName", fileName.c_str());
}

void vtkMRMLMeshSegVolumeNode::ReadXML(const vtkXMLDataElement* constElement, const MeshSegSceneFileContext& context)
{
  auto* element = const_cast<vtkXMLDataElement*>(constElement);
  const char* id = element->GetAttribute("id");
  meshseg::LoadedVolume loaded = meshseg::ReadVolume(
    context.DataFile(element->GetAttribute("fileName"), "Volume element '" + std::string(id ? id : "") + "'"));
  this->Superclass::ReadXML(element, context);
  this->Image = loaded.image;
  this->OriginalComponentType = loaded.componentType;
}
