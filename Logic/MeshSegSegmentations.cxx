#include "MeshSegSegmentations.h"

#include "MeshSegErrors.h"
#include "MeshSegFileUtilities.h"
#include "MeshSegFormat.h"
#include "MeshSegLabelDescriptionFile.h"
#include "MeshSegLabelmap.h"
#include "MeshSegSceneLoading.h"
#include "MeshSegSegmentationFile.h"
#include "MeshSegVolumeIO.h"
#include "vtkMRMLMeshDisplayNode.h"
#include "vtkMeshSegScene.h"

#include <itkImage.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>

namespace fs = std::filesystem;

namespace meshseg {

namespace {

/// The voxels of \p segment in its layer: 1 where the layer holds its label within its extent,
/// on the extent's box (the same spacing and direction, the origin moved to the box).
FloatImage3Pointer SegmentMask(const FloatImage3& layer, const SegmentDescription& segment, size_t& voxels)
{
  const auto& e = segment.extent;
  FloatImage3::IndexType start{ { e[0], e[2], e[4] } };
  FloatImage3::SizeType size{ { size_t(e[1] - e[0] + 1), size_t(e[3] - e[2] + 1), size_t(e[5] - e[4] + 1) } };
  FloatImage3::PointType origin;
  layer.TransformIndexToPhysicalPoint(start, origin);
  auto mask = FloatImage3::New();
  mask->SetRegions(size);
  mask->SetOrigin(origin);
  mask->SetSpacing(layer.GetSpacing());
  mask->SetDirection(layer.GetDirection());
  mask->Allocate();
  const auto layerSize = layer.GetLargestPossibleRegion().GetSize();
  const float label = static_cast<float>(segment.labelValue);
  float* out = mask->GetBufferPointer();
  voxels = 0;
  for (int k = e[4]; k <= e[5]; ++k)
    for (int j = e[2]; j <= e[3]; ++j)
    {
      const float* in = layer.GetBufferPointer() + (size_t(k) * layerSize[1] + size_t(j)) * layerSize[0];
      for (int i = e[0]; i <= e[1]; ++i, ++out)
      {
        *out = in[i] == label ? 1.0f : 0.0f;
        voxels += in[i] == label;
      }
    }
  return mask;
}

/// The box of every label (whole values from 1) in one pass over the voxels.
std::map<int, std::array<int, 6>> LabelBoxes(const FloatImage3& labelmap)
{
  const auto size = labelmap.GetLargestPossibleRegion().GetSize();
  std::map<int, std::array<int, 6>> boxes;
  const float* voxel = labelmap.GetBufferPointer();
  float last = 0.0f;
  std::array<int, 6>* box = nullptr;
  for (int k = 0; k < int(size[2]); ++k)
    for (int j = 0; j < int(size[1]); ++j)
      for (int i = 0; i < int(size[0]); ++i, ++voxel)
      {
        if (*voxel == 0.0f)
          continue;
        if (!box || *voxel != last)
        {
          last = *voxel;
          auto inserted = boxes.try_emplace(int(last), std::array<int, 6>{ { i, i, j, j, k, k } });
          box = &inserted.first->second;
        }
        std::array<int, 6>& b = *box;
        b = { std::min(b[0], i), std::max(b[1], i), std::min(b[2], j), std::max(b[3], j), std::min(b[4], k), std::max(b[5], k) };
      }
  return boxes;
}

/// The nonzero voxels of \p source as runs on \p grid, when the two grids are aligned (the same
/// spacing and direction, the origin on a voxel of the grid); false otherwise.
bool RunsOnGrid(const FloatImage3& source, const FloatImage3& grid, std::vector<VoxelRun>& runs)
{
  for (unsigned d = 0; d < 3; ++d)
  {
    if (std::abs(source.GetSpacing()[d] - grid.GetSpacing()[d]) > 1e-6 * grid.GetSpacing()[d])
      return false;
    for (unsigned c = 0; c < 3; ++c)
      if (std::abs(source.GetDirection()(d, c) - grid.GetDirection()(d, c)) > 1e-6)
        return false;
  }
  itk::ContinuousIndex<double, 3> origin;
  grid.TransformPhysicalPointToContinuousIndex(source.GetOrigin(), origin);
  long long offset[3];
  for (unsigned d = 0; d < 3; ++d)
  {
    offset[d] = std::llround(origin[d]);
    if (std::abs(origin[d] - double(offset[d])) > 1e-3)
      return false;
  }
  const auto size = source.GetLargestPossibleRegion().GetSize();
  const auto gridSize = grid.GetLargestPossibleRegion().GetSize();
  const float* voxel = source.GetBufferPointer();
  runs.clear();
  for (long long k = 0; k < (long long)size[2]; ++k)
    for (long long j = 0; j < (long long)size[1]; ++j, voxel += size[0])
    {
      const long long gj = j + offset[1], gk = k + offset[2];
      if (gj < 0 || gk < 0 || gj >= (long long)gridSize[1] || gk >= (long long)gridSize[2])
        continue;
      for (long long i = 0; i < (long long)size[0];)
      {
        if (voxel[i] == 0.0f)
        {
          ++i;
          continue;
        }
        long long end = i;
        while (end + 1 < (long long)size[0] && voxel[end + 1] != 0.0f)
          ++end;
        const long long first = std::max(0LL, i + offset[0]), last = std::min((long long)gridSize[0] - 1, end + offset[0]);
        if (first <= last)
          runs.push_back({ gk * (long long)gridSize[1] + gj, first, last });
        i = end + 1;
      }
    }
  return true;
}

/// The voxels of each mesh on \p grid: an unchanged imported segment's own, else rasterised.
std::vector<std::vector<VoxelRun>> VoxelsOfMeshes(const std::vector<const vtkMRMLMeshNode*>& meshes,
                                                  const FloatImage3& grid)
{
  std::vector<std::vector<VoxelRun>> runs(meshes.size());
  for (size_t m = 0; m < meshes.size(); ++m)
  {
    const FloatImage3Pointer source = meshes[m]->GetSourceVoxels();
    if (!source || !RunsOnGrid(*source, grid, runs[m]))
      runs[m] = InsideVoxelRuns(meshes[m]->GetMesh(), grid);
  }
  return runs;
}

/// Every box (in \p grid's voxels) must lie inside the reference's voxels; a grid that is not the
/// reference's (or a part of it) is worth a warning.
void CheckOnReference(const FloatImage3& grid, const std::vector<std::pair<std::string, std::array<int, 6>>>& boxes,
                      const FloatImage3& reference, const std::string& what, std::vector<std::string>& warnings)
{
  const auto size = reference.GetLargestPossibleRegion().GetSize();
  for (const auto& [name, e] : boxes)
    for (int corner = 0; corner < 8; ++corner)
    {
      itk::ContinuousIndex<double, 3> index;
      index[0] = (corner & 1 ? e[1] + 0.5 : e[0] - 0.5);
      index[1] = (corner & 2 ? e[3] + 0.5 : e[2] - 0.5);
      index[2] = (corner & 4 ? e[5] + 0.5 : e[4] - 0.5);
      FloatImage3::PointType point;
      grid.TransformContinuousIndexToPhysicalPoint(index, point);
      itk::ContinuousIndex<double, 3> inReference;
      reference.TransformPhysicalPointToContinuousIndex(point, inReference);
      for (unsigned d = 0; d < 3; ++d)
        if (inReference[d] < -0.51 || inReference[d] > double(size[d]) - 0.49)
          throw DataError(what + ": segment '" + name + "' reaches outside the volume (to " +
                          Format("(%.1f, %.1f, %.1f) mm", point[0], point[1], point[2]) +
                          "); is it the volume's segmentation?");
    }
  bool sameGrid = true;
  for (unsigned d = 0; d < 3; ++d)
  {
    sameGrid = sameGrid && std::abs(grid.GetSpacing()[d] - reference.GetSpacing()[d]) <= 1e-4 * reference.GetSpacing()[d];
    for (unsigned c = 0; c < 3; ++c)
      sameGrid = sameGrid && std::abs(grid.GetDirection()(d, c) - reference.GetDirection()(d, c)) <= 1e-4;
  }
  itk::ContinuousIndex<double, 3> originInReference;
  reference.TransformPhysicalPointToContinuousIndex(grid.GetOrigin(), originInReference);
  for (unsigned d = 0; d < 3; ++d)
    sameGrid = sameGrid && std::abs(originInReference[d] - std::round(originInReference[d])) <= 1e-3;
  if (!sameGrid)
    warnings.push_back(what + ": its voxel grid is not the volume's; the surfaces are placed by their physical "
                              "position");
}

SegmentationRead ReadSegmentationFileAsMeshes(const SegmentationFile& file, const FloatImage3* reference,
                                              const LabelmapSurfaceSettings& settings, const std::string& what,
                                              const std::function<void(double)>& progress)
{
  SegmentationRead read;
  std::vector<std::pair<std::string, std::array<int, 6>>> boxes;
  std::vector<std::pair<const SegmentDescription*, FloatImage3Pointer>> masks;
  for (const SegmentDescription& segment : file.segments)
  {
    size_t voxels = 0;
    FloatImage3Pointer mask;
    if (!file.layers.empty() && segment.extent[0] <= segment.extent[1] && segment.extent[2] <= segment.extent[3] &&
        segment.extent[4] <= segment.extent[5])
      mask = SegmentMask(*file.layers[segment.layer], segment, voxels);
    if (voxels == 0)
    {
      read.warnings.push_back(what + ": segment '" + segment.name + "' is empty; it was left out (no voxel of label " +
                              std::to_string(segment.labelValue) + " in layer " + std::to_string(segment.layer) +
                              " within its extent)");
      continue;
    }
    boxes.emplace_back(segment.name, segment.extent);
    masks.emplace_back(&segment, mask);
  }
  if (masks.empty())
    throw DataError(what + ": no segment has a voxel" +
                    (file.segments.empty() ? std::string()
                                           : " (segment '" + file.segments.front().name + "': no voxel of label " +
                                               std::to_string(file.segments.front().labelValue) + " in layer " +
                                               std::to_string(file.segments.front().layer) + " within its extent)"));
  if (reference)
    CheckOnReference(*file.layers.front(), boxes, *reference, what, read.warnings);
  for (const auto& [segment, mask] : masks)
  {
    SegmentMesh mesh;
    mesh.name = segment->name;
    mesh.color = segment->color;
    mesh.properties = { segment->labelValue, segment->id, segment->nameAutoGenerated, segment->colorAutoGenerated,
                        segment->tags };
    mesh.mesh = LabelmapToMesh(*mask, 1.0, settings).mesh;
    mesh.sourceVoxels = mask;
    read.segments.push_back(std::move(mesh));
    if (progress)
      progress(double(read.segments.size()) / double(masks.size()));
  }
  return read;
}

SegmentationRead ReadLabelmapAsMeshes(const FloatImage3& labelmap, const std::vector<LabelDescription>& labels,
                                      const FloatImage3* reference, const LabelmapSurfaceSettings& settings,
                                      const std::string& what, const std::function<void(double)>& progress)
{
  const std::vector<double> present = LabelsPresent(labelmap);
  if (present.empty())
    throw DataError(what + ": the labelmap has no label (every voxel is 0)");
  for (double value : present)
    if (value != std::round(value) || value < 1.0 || value > 16777216.0)
      throw DataError(what + ": the voxel value " + Format("%g", value) +
                      " is not a label (labels are whole numbers from 1, 0 for background)");
  SegmentationRead read;
  if (reference)
  {
    const auto size = labelmap.GetLargestPossibleRegion().GetSize();
    CheckOnReference(labelmap, { { "every label", { 0, int(size[0]) - 1, 0, int(size[1]) - 1, 0, int(size[2]) - 1 } } },
                     *reference, what, read.warnings);
  }
  std::map<int, const LabelDescription*> described;
  for (const LabelDescription& label : labels)
    described[label.value] = &label;
  // Each label on its box (one pass over the labelmap for all the boxes), which is also the
  // segment's source voxels.
  const std::map<int, std::array<int, 6>> boxes = LabelBoxes(labelmap);
  int index = 0;
  for (const auto& [label, box] : boxes)
  {
    SegmentDescription voxelsOfLabel;
    voxelsOfLabel.labelValue = label;
    voxelsOfLabel.extent = box;
    size_t voxels = 0;
    SegmentMesh mesh;
    mesh.sourceVoxels = SegmentMask(labelmap, voxelsOfLabel, voxels);
    mesh.mesh = LabelmapToMesh(*mesh.sourceVoxels, 1.0, settings).mesh;
    mesh.properties.labelValue = label;
    const auto found = described.find(label);
    if (found != described.end())
    {
      const LabelDescription& d = *found->second;
      mesh.name = d.name;
      mesh.color = { d.rgb[0] / 255.0, d.rgb[1] / 255.0, d.rgb[2] / 255.0 };
      mesh.visible = d.visible;
    }
    else
    {
      mesh.name = "Label " + std::to_string(label);
      mesh.color = DefaultSegmentColor(index);
      mesh.properties.nameAutoGenerated = mesh.properties.colorAutoGenerated = true;
    }
    read.segments.push_back(std::move(mesh));
    ++index;
    if (progress)
      progress(double(index) / double(boxes.size()));
  }
  return read;
}

/// Label values for the meshes: each mesh's own, or the smallest positive value no mesh has; with
/// \p unique, a value an earlier mesh took is replaced as well.
std::vector<double> LabelValues(const std::vector<const vtkMRMLMeshNode*>& meshes, bool unique,
                                std::vector<std::string>& warnings)
{
  std::set<int> used;
  for (const vtkMRMLMeshNode* mesh : meshes)
    used.insert(mesh->GetSegmentProperties().labelValue);
  std::set<int> taken;
  std::vector<double> values;
  int next = 1;
  for (const vtkMRMLMeshNode* mesh : meshes)
  {
    int value = mesh->GetSegmentProperties().labelValue;
    const bool repeated = unique && value > 0 && taken.count(value);
    if (value <= 0 || repeated)
    {
      while (used.count(next))
        ++next;
      if (repeated)
        warnings.push_back("'" + mesh->GetName() + "' has label value " + std::to_string(value) +
                           " as an earlier mesh has; it is written as " + std::to_string(next));
      value = next;
      used.insert(value);
    }
    taken.insert(value);
    values.push_back(value);
  }
  return values;
}

std::array<double, 3> ColorOf(const vtkMRMLMeshNode* mesh, int index)
{
  const vtkMRMLMeshDisplayNode* display = mesh->GetDisplayNode();
  return display ? display->GetColor() : DefaultSegmentColor(index);
}

/// Slicer's conversion parameter "Reference image geometry": the image-to-world matrix in RAS
/// (row by row) and the extent, each followed by ';'.
std::string ReferenceGeometryParameter(const FloatImage3& reference)
{
  std::string geometry;
  const auto size = reference.GetLargestPossibleRegion().GetSize();
  for (unsigned row = 0; row < 4; ++row)
    for (unsigned column = 0; column < 4; ++column)
    {
      const double flip = row < 2 ? -1.0 : 1.0; // LPS to RAS
      double value = row == 3 ? (column == 3 ? 1.0 : 0.0)
                     : column == 3 ? flip * reference.GetOrigin()[row]
                                   : flip * reference.GetDirection()(row, column) * reference.GetSpacing()[column];
      geometry += Format("%.17g", value + 0.0) + ";";
    }
  for (unsigned d = 0; d < 3; ++d)
    geometry += "0;" + std::to_string(size[d] - 1) + ";";
  return "Reference image geometry|" + geometry + "|Image geometry description string determining the geometry of "
         "the labelmap that is created in course of conversion.";
}

void SaveSlicerSegmentation(const std::string& path, const std::vector<const vtkMRMLMeshNode*>& meshes,
                            const FloatImage3& reference, std::vector<std::string>& warnings)
{
  const std::vector<double> values = LabelValues(meshes, false, warnings);
  LayeredLabelmap layered = RunsToLayers(VoxelsOfMeshes(meshes, reference), values, reference);
  SegmentationFile file;
  file.layers = layered.layers;
  file.conversionParameters = ReferenceGeometryParameter(reference);
  std::set<std::string> ids;
  for (const vtkMRMLMeshNode* mesh : meshes)
    ids.insert(mesh->GetSegmentProperties().segmentID);
  std::set<std::string> written;
  for (size_t m = 0; m < meshes.size(); ++m)
  {
    const SegmentProperties& p = meshes[m]->GetSegmentProperties();
    SegmentDescription segment;
    segment.id = p.segmentID;
    for (int n = int(m) + 1; segment.id.empty() || written.count(segment.id); ++n)
      if (!ids.count("Segment_" + std::to_string(n)))
        segment.id = "Segment_" + std::to_string(n);
    written.insert(segment.id);
    segment.name = meshes[m]->GetName().empty() ? segment.id : meshes[m]->GetName();
    segment.color = ColorOf(meshes[m], int(m));
    segment.nameAutoGenerated = p.nameAutoGenerated;
    segment.colorAutoGenerated = p.colorAutoGenerated;
    segment.labelValue = static_cast<int>(values[m]);
    segment.layer = layered.layerOfMesh[m];
    segment.extent = layered.extentOfMesh[m];
    segment.tags = p.tags;
    if (segment.extent[0] > segment.extent[1])
      warnings.push_back("'" + segment.name + "' holds no voxel centre of the grid: it is written as an empty segment");
    file.segments.push_back(std::move(segment));
  }
  WriteSegmentationFile(file, path);
}

void SaveLabelmap(const std::string& path, const std::vector<const vtkMRMLMeshNode*>& meshes,
                  const FloatImage3& reference, const std::string& labelFile, std::vector<std::string>& warnings)
{
  const std::vector<double> values = LabelValues(meshes, true, warnings);
  std::vector<LabelDescription> labels;
  for (size_t m = 0; m < meshes.size(); ++m)
  {
    LabelDescription label;
    label.value = static_cast<int>(values[m]);
    const std::array<double, 3> color = ColorOf(meshes[m], int(m));
    for (int c = 0; c < 3; ++c)
      label.rgb[c] = static_cast<int>(std::lround(std::clamp(color[c], 0.0, 1.0) * 255.0));
    if (const vtkMRMLMeshDisplayNode* display = meshes[m]->GetDisplayNode())
    {
      label.opacity = display->GetOpacity();
      label.visible = display->GetVisibility2D();
      label.meshVisible = display->GetVisibility3D();
    }
    label.name = meshes[m]->GetName();
    std::replace(label.name.begin(), label.name.end(), '\n', ' ');
    labels.push_back(std::move(label));
  }
  FloatImage3Pointer labelmap = RunsToLabelmap(VoxelsOfMeshes(meshes, reference), values, reference);
  WriteVolume(labelmap, LabelComponentType(values), path);
  WriteLabelDescriptionFile(labels, labelFile.empty() ? LabelDescriptionPathFor(path) : labelFile);
}

} // namespace

SegmentationRead ReadSegmentation(const std::string& path, const FloatImage3* reference, const std::string& labelFile,
                                  const LabelmapSurfaceSettings& settings, const std::function<void(double)>& progress)
{
  const std::string what = "'" + path + "'";
  RequireExistingPath(path);
  const std::string extension = FileExtension(path);
  const bool nrrd = extension == ".nrrd" || extension == ".nhdr";
  if (IsSegmentationFilePath(path) || (nrrd && ReadVolumeFields(path).count("Segment0_ID")))
  {
    SegmentationFile file = ReadSegmentationFile(path);
    if (!file.segments.empty())
      return ReadSegmentationFileAsMeshes(file, reference, settings, what, progress);
  }
  const std::string labelsPath = !labelFile.empty() ? labelFile
                                 : fs::exists(LabelDescriptionPathFor(path)) ? LabelDescriptionPathFor(path)
                                                                             : std::string();
  const std::vector<LabelDescription> labels =
    labelsPath.empty() ? std::vector<LabelDescription>() : ReadLabelDescriptionFile(labelsPath);
  const LoadedVolume labelmap = ReadVolume(path);
  return ReadLabelmapAsMeshes(*labelmap.image, labels, reference, settings, what, progress);
}

std::vector<vtkMRMLMeshNode*> AddSegmentation(vtkMeshSegScene* scene, const SegmentationRead& read)
{
  if (!scene)
    throw std::invalid_argument("AddSegmentation: no scene");
  std::vector<vtkMRMLMeshNode*> nodes;
  vtkMeshSegSceneBatch batch(scene);
  try
  {
    for (const SegmentMesh& segment : read.segments)
    {
      vtkMRMLMeshNode* node = AddMesh(scene, segment.mesh, segment.name);
      nodes.push_back(node);
      node->SetSegmentProperties(segment.properties);
      node->SetSourceVoxels(segment.sourceVoxels);
      vtkMRMLMeshDisplayNode* display = node->GetDisplayNode();
      display->SetColor(segment.color);
      display->SetVisibility2D(segment.visible);
      display->SetVisibility3D(segment.visible);
    }
  }
  catch (...)
  {
    for (vtkMRMLMeshNode* node : nodes) // all or nothing: the scene as it was
    {
      vtkMRMLMeshDisplayNode* display = node->GetDisplayNode();
      scene->RemoveNode(node);
      scene->RemoveNode(display);
    }
    throw;
  }
  return nodes;
}

std::vector<std::string> SaveSegmentation(const std::string& path, const std::vector<const vtkMRMLMeshNode*>& meshes,
                                          const FloatImage3& reference, const std::string& labelFile)
{
  if (meshes.empty() || std::find(meshes.begin(), meshes.end(), nullptr) != meshes.end())
    throw std::invalid_argument("SaveSegmentation: give one mesh or more");
  ValidateImage(&reference, "SaveSegmentation: the reference volume");
  std::vector<std::string> warnings;
  if (IsSegmentationFilePath(path))
    SaveSlicerSegmentation(path, meshes, reference, warnings);
  else
    SaveLabelmap(path, meshes, reference, labelFile, warnings);
  return warnings;
}

} // namespace meshseg
