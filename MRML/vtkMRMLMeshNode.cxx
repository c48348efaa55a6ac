#include "vtkMRMLMeshNode.h"

#include "MeshSegErrors.h"
#include "MeshSegMeshIO.h"
#include "MeshSegPolyDataConversion.h"
#include "vtkMRMLMeshDisplayNode.h"
#include "vtkMeshSegScene.h"

#include <itkImage.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkXMLDataElement.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

vtkStandardNewMacro(vtkMRMLMeshNode);

vtkMRMLMeshNode::vtkMRMLMeshNode()
{
  this->StoreCopy(meshseg::SurfaceMesh());
}

vtkMRMLMeshNode::~vtkMRMLMeshNode() = default;

bool vtkMRMLMeshNode::SoleOwner() const
{
  return this->Writable && this->Mesh.use_count() == 1;
}

void vtkMRMLMeshNode::StoreCopy(const meshseg::SurfaceMesh& mesh)
{
  auto copy = std::make_shared<meshseg::SurfaceMesh>(mesh);
  this->Writable = copy.get();
  this->Mesh = std::move(copy);
}

meshseg::SurfaceMesh& vtkMRMLMeshNode::Own()
{
  if (!this->SoleOwner())
    this->StoreCopy(*this->Mesh);
  return *this->Writable;
}

void vtkMRMLMeshNode::RequireUnlocked() const
{
  if (this->IsLocked())
    throw std::logic_error("The mesh '" + this->GetName() + "' is in use (" + this->GetLockReason() + ")");
}

void vtkMRMLMeshNode::Store(const meshseg::SurfaceMesh& mesh)
{
  if (this->SoleOwner())
    *this->Writable = mesh; // reuses the buffers
  else
    this->StoreCopy(mesh);
}

void vtkMRMLMeshNode::SetMesh(const meshseg::SurfaceMesh& mesh)
{
  this->RequireUnlocked();
  this->Store(mesh);
  this->TopologyModified();
}

void vtkMRMLMeshNode::SetMeshWithCurrentNormals(const meshseg::SurfaceMesh& mesh)
{
  this->RequireUnlocked();
  this->Store(mesh);
  ++this->TopologyVersion;
  this->MeshChanged();
}

void vtkMRMLMeshNode::AdoptMesh(std::shared_ptr<const meshseg::SurfaceMesh> mesh)
{
  this->RequireUnlocked();
  if (!mesh)
    throw std::invalid_argument("AdoptMesh: no mesh given");
  this->Mesh = std::move(mesh);
  this->Writable = nullptr;
  ++this->TopologyVersion;
  this->MeshChanged();
}

std::shared_ptr<const meshseg::SurfaceMesh> vtkMRMLMeshNode::ShareMesh() const
{
  this->RequireUnlocked();
  return this->Mesh;
}

void vtkMRMLMeshNode::SetPoints(const std::vector<meshseg::SurfaceMesh::Point>& points)
{
  this->RequireUnlocked();
  if (points.size() != this->GetMesh().n_vertices())
    throw std::invalid_argument("SetPoints: " + std::to_string(points.size()) + " positions for " +
                                std::to_string(this->GetMesh().n_vertices()) + " vertices");
  for (size_t i = 0; i < points.size(); ++i)
    for (int d = 0; d < 3; ++d)
      if (!std::isfinite(points[i][d]))
        throw std::invalid_argument("SetPoints: vertex " + std::to_string(i) + " has a non-finite coordinate");
  meshseg::SurfaceMesh& mesh = this->Own();
  for (const auto vh : mesh.vertices())
    mesh.set_point(vh, points[vh.idx()]);
  this->PointsModified();
}

void vtkMRMLMeshNode::PointsModified()
{
  this->Own().update_normals();
  this->MeshChanged();
}

void vtkMRMLMeshNode::PointsModified(const std::vector<int>& movedVertices)
{
  this->UpdateNormals(movedVertices);
  this->MeshChanged();
}

void vtkMRMLMeshNode::PointsModified(const meshseg::VertexPatch& patch)
{
  meshseg::UpdatePatchNormals(this->Own(), patch);
  this->MeshChanged();
}

void vtkMRMLMeshNode::MeshChanged()
{
  ++this->PointsVersion;
  this->InvokeCustomModifiedEvent(MeshModifiedEvent);
  this->Modified();
}

void vtkMRMLMeshNode::UpdateNormals(const std::vector<int>& movedVertices)
{
  if (!movedVertices.empty())
    this->Normals.Update(this->Own(), movedVertices);
}

void vtkMRMLMeshNode::TopologyModified()
{
  ++this->TopologyVersion;
  this->PointsModified();
}

vtkPolyData* vtkMRMLMeshNode::GetPolyData()
{
  if (!this->PolyData || this->PolyDataTopologyVersion != this->TopologyVersion)
    this->PolyData = meshseg::SurfaceMeshToPolyData(this->GetMesh());
  else if (this->PolyDataPointsVersion != this->PointsVersion)
    meshseg::UpdatePolyDataPoints(this->GetMesh(), this->PolyData);
  this->PolyDataTopologyVersion = this->TopologyVersion;
  this->PolyDataPointsVersion = this->PointsVersion;
  return this->PolyData;
}

void vtkMRMLMeshNode::SetDisplayNodeID(const std::string& id)
{
  if (id == this->DisplayNodeID)
    return;
  this->DisplayNodeID = id;
  this->Modified();
}

vtkMRMLMeshDisplayNode* vtkMRMLMeshNode::GetDisplayNode() const
{
  if (!this->GetScene() || this->DisplayNodeID.empty())
    return nullptr;
  return vtkMRMLMeshDisplayNode::SafeDownCast(this->GetScene()->GetNodeByID(this->DisplayNodeID));
}

void vtkMRMLMeshNode::ResolveReferences(vtkMeshSegScene* scene)
{
  vtkMRMLMeshSegNode* display = this->DisplayNodeID.empty() ? nullptr : scene->GetNodeByID(this->DisplayNodeID);
  if (display && !vtkMRMLMeshDisplayNode::SafeDownCast(display))
    throw meshseg::DataError("Mesh '" + this->GetName() + "': its displayNodeID '" + this->DisplayNodeID +
                             "' is a " + display->GetNodeTagName() + ", not a mesh display node");
}

std::vector<std::string> vtkMRMLMeshNode::GetReferencedNodeIDs() const
{
  if (this->DisplayNodeID.empty())
    return {};
  return { this->DisplayNodeID };
}

void vtkMRMLMeshNode::UpdateReferenceID(const std::string& oldID, const std::string& newID)
{
  if (this->DisplayNodeID == oldID)
    this->DisplayNodeID = newID;
}

meshseg::FloatImage3Pointer vtkMRMLMeshNode::GetSourceVoxels() const
{
  // Every change of the mesh, of its points or its topology, raises the points version.
  return this->PointsVersion == this->SourcePointsVersion ? this->SourceVoxels : nullptr;
}

void vtkMRMLMeshNode::SetSourceVoxels(meshseg::FloatImage3Pointer voxels)
{
  this->SourceVoxels = voxels;
  this->SourcePointsVersion = this->PointsVersion;
}

void vtkMRMLMeshNode::SetName(const std::string& name)
{
  if (name != this->GetName())
    this->Segment.nameAutoGenerated = false;
  this->Superclass::SetName(name);
}

void vtkMRMLMeshNode::SetSegmentProperties(const meshseg::SegmentProperties& properties)
{
  if (properties.labelValue < 0)
    throw std::invalid_argument("A segment's label value is not negative (0: none chosen)");
  for (const auto& [key, value] : properties.tags)
    if (key.empty() || key.find_first_of(":|") != std::string::npos || value.find('|') != std::string::npos)
      throw std::invalid_argument("The segment tag '" + key + ":" + value +
                                  "' cannot be saved: a key is not empty and holds no ':' or '|', a value no '|'");
  this->Segment = properties;
  this->Modified();
}

void vtkMRMLMeshNode::WriteXML(vtkXMLDataElement* element, const MeshSegSceneFileContext& context) const
{
  this->Superclass::WriteXML(element, context);
  const std::string fileName = context.fileStem + "." + this->GetID() + context.generation + ".vtp";
  meshseg::WriteSurfaceMesh(this->GetMesh(), (std::filesystem::path(context.folder) / fileName).string());
  element->SetAttribute("fileName", fileName.c_str());
  if (!this->DisplayNodeID.empty())
    element->SetAttribute("displayNodeID", this->DisplayNodeID.c_str());
  const meshseg::SegmentProperties& segment = this->Segment;
  if (segment.labelValue > 0)
    element->SetIntAttribute("labelValue", segment.labelValue);
  if (!segment.segmentID.empty())
    element->SetAttribute("segmentID", segment.segmentID.c_str());
  if (segment.nameAutoGenerated)
    element->SetAttribute("nameAutoGenerated", "true");
  if (segment.colorAutoGenerated)
    element->SetAttribute("colorAutoGenerated", "true");
  if (!segment.tags.empty())
  {
    std::string tags; // Slicer's notation: key:value|key:value|
    for (const auto& [key, value] : segment.tags)
      tags += key + ":" + value + "|";
    element->SetAttribute("segmentTags", tags.c_str());
  }
}

void vtkMRMLMeshNode::ReadXML(const vtkXMLDataElement* constElement, const MeshSegSceneFileContext& context)
{
  auto* element = const_cast<vtkXMLDataElement*>(constElement);
  const char* id = element->GetAttribute("id");
  meshseg::SurfaceMesh mesh = meshseg::ReadSurfaceMesh(
    context.DataFile(element->GetAttribute("fileName"), "Mesh element '" + std::string(id ? id : "") + "'"));
  this->Superclass::ReadXML(element, context);
  const char* displayNodeID = element->GetAttribute("displayNodeID");
  meshseg::SegmentProperties segment;
  ReadNumberAttribute(element, "labelValue", segment.labelValue);
  if (segment.labelValue < 0)
    throw meshseg::DataError("Mesh element '" + std::string(id ? id : "") + "': labelValue is negative");
  const char* segmentID = element->GetAttribute("segmentID");
  segment.segmentID = segmentID ? segmentID : "";
  const char* nameAuto = element->GetAttribute("nameAutoGenerated");
  const char* colorAuto = element->GetAttribute("colorAutoGenerated");
  segment.nameAutoGenerated = nameAuto && std::string(nameAuto) == "true";
  segment.colorAutoGenerated = colorAuto && std::string(colorAuto) == "true";
  if (const char* tags = element->GetAttribute("segmentTags"))
  {
    std::string text = tags;
    for (size_t start = 0; start < text.size();)
    {
      const size_t end = std::min(text.find('|', start), text.size());
      const std::string tag = text.substr(start, end - start);
      const size_t colon = tag.find(':');
      if (colon != std::string::npos && colon > 0)
        segment.tags.emplace_back(tag.substr(0, colon), tag.substr(colon + 1));
      start = end + 1;
    }
  }
  this->DisplayNodeID = displayNodeID ? displayNodeID : "";
  this->Segment = segment;
  this->Store(mesh);
  ++this->TopologyVersion;
}
