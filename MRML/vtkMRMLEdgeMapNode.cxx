#include "vtkMRMLEdgeMapNode.h"

#include "MeshSegErrors.h"
#include "MeshSegFileUtilities.h"
#include "vtkMRMLMeshSegVolumeNode.h"
#include "vtkMeshSegScene.h"

#include <vtkObjectFactory.h>
#include <vtkXMLDataElement.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

vtkStandardNewMacro(vtkMRMLEdgeMapNode);

namespace {
constexpr char Magic[8] = { 'M', 'S', 'E', 'D', 'G', 'E', 'S', '1' };

struct FileHeader
{
  char magic[8];
  uint64_t count;
  uint32_t classes;
  uint32_t reserved;
  uint64_t dimensions[3];
  double spacing[3], origin[3], direction[9];
  int64_t box[6];
  double meshExtent[3], meshCentre[3];
};
} // namespace

void vtkMRMLEdgeMapNode::SetEdges(std::vector<EdgeVoxel> edges, const Geometry& geometry, const std::array<int64_t, 6>& box)
{
  std::sort(edges.begin(), edges.end(), [](const EdgeVoxel& a, const EdgeVoxel& b) { return a.voxel < b.voxel; });
  for (size_t i = 1; i < edges.size(); ++i)
    if (edges[i].voxel == edges[i - 1].voxel)
      throw meshseg::DataError("Edge map: voxel " + std::to_string(edges[i].voxel) + " is given twice");
  uint32_t classes = 0;
  for (const EdgeVoxel& e : edges)
    classes = std::max(classes, e.edgeClass + 1);
  this->Edges = std::move(edges);
  this->VolumeGeometry = geometry;
  this->Box = box;
  this->NumberOfClasses = classes;
  this->Modified();
}

vtkMRMLEdgeMapNode::Geometry vtkMRMLEdgeMapNode::GeometryOf(const vtkMRMLMeshSegVolumeNode* volume)
{
  Geometry g;
  const auto dimensions = volume->GetDimensions();
  const auto direction = volume->GetDirection();
  for (int d = 0; d < 3; ++d)
  {
    g.dimensions[d] = dimensions[d];
    g.spacing[d] = volume->GetSpacing()[d];
    g.origin[d] = volume->GetOrigin()[d];
    for (int c = 0; c < 3; ++c)
      g.direction[3 * d + c] = direction[d][c];
  }
  return g;
}

bool vtkMRMLEdgeMapNode::Matches(const Geometry& g, std::string* why) const
{
  auto fail = [&](const char* what) {
    if (why)
      *why = what;
    return false;
  };
  const Geometry& m = this->VolumeGeometry;
  if (g.dimensions != m.dimensions)
    return fail("sizes differ");
  for (int d = 0; d < 3; ++d)
  {
    if (std::abs(g.spacing[d] - m.spacing[d]) > 1e-4 * m.spacing[d])
      return fail("spacings differ");
    if (std::abs(g.origin[d] - m.origin[d]) > 1e-3 * m.spacing[d])
      return fail("origins differ");
  }
  for (int i = 0; i < 9; ++i)
    if (std::abs(g.direction[i] - m.direction[i]) > 1e-5)
      return fail("directions differ");
  return true;
}

void vtkMRMLEdgeMapNode::SetMeshReference(const std::array<double, 3>& extent, const std::array<double, 3>& centre)
{
  this->MeshExtent = extent;
  this->MeshCentre = centre;
}

void vtkMRMLEdgeMapNode::WriteFile(const std::string& path) const
{
  meshseg::WriteAtomically(path, [&](const std::string& temporary) {
    FileHeader header{};
    std::memcpy(header.magic, Magic, sizeof(Magic));
    header.count = this->Edges.size();
    header.classes = this->NumberOfClasses;
    for (int d = 0; d < 3; ++d)
    {
      header.dimensions[d] = this->VolumeGeometry.dimensions[d];
      header.spacing[d] = this->VolumeGeometry.spacing[d];
      header.origin[d] = this->VolumeGeometry.origin[d];
      header.meshExtent[d] = this->MeshExtent[d];
      header.meshCentre[d] = this->MeshCentre[d];
    }
    std::copy(this->VolumeGeometry.direction.begin(), this->VolumeGeometry.direction.end(), header.direction);
    std::copy(this->Box.begin(), this->Box.end(), header.box);
    std::ofstream out(temporary, std::ios::binary);
    out.write(reinterpret_cast<const char*>(&header), sizeof(header));
    out.write(reinterpret_cast<const char*>(this->Edges.data()),
              static_cast<std::streamsize>(this->Edges.size() * sizeof(EdgeVoxel)));
    out.flush();
    if (!out)
      throw meshseg::FileError(meshseg::FileError::Reason::Unwritable, "Cannot write edge map '" + path + "'");
  });
}

void vtkMRMLEdgeMapNode::ReadFile(const std::string& path)
{
  meshseg::RequireExistingPath(path);
  std::ifstream in(path, std::ios::binary);
  FileHeader header{};
  if (!in.read(reinterpret_cast<char*>(&header), sizeof(header)) || std::memcmp(header.magic, Magic, sizeof(Magic)) != 0)
    throw meshseg::DataError("'" + path + "' is not an edge map file");
  const auto size = std::filesystem::file_size(path);
  if (size != sizeof(header) + header.count * sizeof(EdgeVoxel))
    throw meshseg::DataError("'" + path + "' is truncated or has trailing data");
  std::vector<EdgeVoxel> edges(header.count);
  in.read(reinterpret_cast<char*>(edges.data()), static_cast<std::streamsize>(edges.size() * sizeof(EdgeVoxel)));
  if (!in)
    throw meshseg::DataError("'" + path + "' could not be read");
  Geometry geometry;
  std::array<int64_t, 6> box;
  std::array<double, 3> extent, centre;
  for (int d = 0; d < 3; ++d)
  {
    geometry.dimensions[d] = header.dimensions[d];
    geometry.spacing[d] = header.spacing[d];
    geometry.origin[d] = header.origin[d];
    extent[d] = header.meshExtent[d];
    centre[d] = header.meshCentre[d];
  }
  std::copy(header.direction, header.direction + 9, geometry.direction.begin());
  std::copy(header.box, header.box + 6, box.begin());
  const uint64_t voxels = geometry.dimensions[0] * geometry.dimensions[1] * geometry.dimensions[2];
  for (const EdgeVoxel& e : edges)
    if (e.voxel >= voxels || e.edgeClass >= header.classes)
      throw meshseg::DataError("'" + path + "' has an edge voxel outside its volume or class range");
  this->SetEdges(std::move(edges), geometry, box);
  this->SetMeshReference(extent, centre);
}

void vtkMRMLEdgeMapNode::WriteXML(vtkXMLDataElement* element, const MeshSegSceneFileContext& context) const
{
  this->Superclass::WriteXML(element, context);
  const std::string fileName = context.fileStem + "." + this->GetID() + context.generation + ".edges";
  this->WriteFile((std::filesystem::path(context.folder) / fileName).string());
  element->SetAttribute("fileName", fileName.c_str());
  element->SetAttribute("volumeID", this->VolumeID.c_str());
  element->SetAttribute("description", this->Description.c_str());
}

void vtkMRMLEdgeMapNode::ReadXML(const vtkXMLDataElement* constElement, const MeshSegSceneFileContext& context)
{
  auto* element = const_cast<vtkXMLDataElement*>(constElement);
  const char* fileName = element->GetAttribute("fileName");
  const char* volumeID = element->GetAttribute("volumeID");
  if (!fileName || !volumeID)
    throw meshseg::DataError("Edge map element needs fileName and volumeID");
  this->ReadFile(context.DataFile(fileName, "Edge map element"));
  this->Superclass::ReadXML(element, context);
  this->VolumeID = volumeID;
  const char* description = element->GetAttribute("description");
  this->Description = description ? description : "";
}

std::vector<std::string> vtkMRMLEdgeMapNode::GetReferencedNodeIDs() const
{
  return this->VolumeID.empty() ? std::vector<std::string>{} : std::vector<std::string>{ this->VolumeID };
}

void vtkMRMLEdgeMapNode::UpdateReferenceID(const std::string& oldID, const std::string& newID)
{
  if (this->VolumeID == oldID)
    this->VolumeID = newID;
}

void vtkMRMLEdgeMapNode::ResolveReferences(vtkMeshSegScene* scene)
{
  auto* volume = vtkMRMLMeshSegVolumeNode::SafeDownCast(scene->GetNodeByID(this->VolumeID));
  if (!volume)
    throw meshseg::StaleDataError("Edge map '" + this->GetName() + "' refers to missing volume '" + this->VolumeID + "'");
  std::string why;
  if (!this->Matches(GeometryOf(volume), &why))
    throw meshseg::StaleDataError("Edge map '" + this->GetName() + "' does not match volume '" + volume->GetName() +
                                  "' (" + why + "); it is left out and will be computed again");
}
