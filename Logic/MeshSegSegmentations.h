#pragma once
// Segmentations in and out of the scene (docs/segmentations.md): 3D Slicer's segmentation file
// (.seg.nrrd, MeshSegSegmentationFile.h) and plain labelmaps (NRRD, NIfTI, MetaImage) with an
// ITK-SNAP label file (MeshSegLabelDescriptionFile.h) become meshes that are segments (a name, a
// colour, a label value, a visibility), and meshes go back the same ways. The surfaces are made
// by LabelmapToMesh (MeshSegLabelmapSurface.h), the labelmaps by the rasteriser of
// MeshSegLabelmap.h.

#include "MeshSegImageForward.h"
#include "MeshSegLabelmapSurface.h"
#include "MeshSegLogicExport.h"
#include "MeshSegSurfaceMesh.h"
#include "vtkMRMLMeshNode.h"

#include <array>
#include <functional>
#include <string>
#include <vector>

class vtkMeshSegScene;

namespace meshseg {

struct SegmentMesh
{
  std::string name;
  std::array<double, 3> color{ { 0.5, 0.5, 0.5 } };
  bool visible = true;
  SegmentProperties properties;
  SurfaceMesh mesh;
  FloatImage3Pointer sourceVoxels; ///< nonzero inside, on the segment's box (vtkMRMLMeshNode::GetSourceVoxels)
};

struct SegmentationRead
{
  std::vector<SegmentMesh> segments; ///< in the file's order (a labelmap's: ascending label values)
  /// What was left out or is worth knowing: an empty segment, a grid that differs from the
  /// reference volume's.
  std::vector<std::string> warnings;
};

/// Reads a segmentation: a .seg.nrrd (or any NRRD with segment fields), or a labelmap whose names
/// and colours come from \p labelFile (when empty: LabelDescriptionPathFor(path) if that file
/// exists), and makes each segment that has voxels a valid mesh. With a reference volume every
/// segment must lie inside it. Touches no scene, so it may run on a task's thread; \p progress
/// (when given) is called with the fraction done after each segment, and may throw to stop.
/// Throws FileError, DataError (a bad file, no segment with voxels, a segment outside the
/// reference) or what LabelmapToMesh throws.
MESHSEGLOGIC_EXPORT SegmentationRead ReadSegmentation(const std::string& path, const FloatImage3* reference = nullptr,
                                                     const std::string& labelFile = "",
                                                     const LabelmapSurfaceSettings& settings = {},
                                                     const std::function<void(double)>& progress = {});

/// Adds the segments in one scene batch, each a mesh node with its display node; returns them.
MESHSEGLOGIC_EXPORT std::vector<vtkMRMLMeshNode*> AddSegmentation(vtkMeshSegScene* scene, const SegmentationRead& read);

/// Writes meshes as a segmentation on the reference's grid, by the extension of \p path:
/// - .seg.nrrd: every mesh a segment with its name, colour, ID and tags; meshes that overlap, or
///   that share a label value, in separate layers;
/// - .nrrd, .nii, .nii.gz, .mha: one labelmap (where meshes overlap the later mesh wins) and its
///   ITK-SNAP label file (\p labelFile, or LabelDescriptionPathFor(path)).
/// A mesh that is an unchanged imported segment on a grid aligned with the reference's gives its
/// source voxels exactly (vtkMRMLMeshNode::GetSourceVoxels); every other mesh is rasterised.
/// A mesh's label value is its own, or for a mesh without one (and in a labelmap, for one whose
/// value an earlier mesh has) the smallest value no other mesh has. Returns warnings (a value
/// changed, a mesh that covers no voxel). Throws std::invalid_argument (no mesh, an open mesh),
/// FileError.
MESHSEGLOGIC_EXPORT std::vector<std::string> SaveSegmentation(const std::string& path,
                                                              const std::vector<const vtkMRMLMeshNode*>& meshes,
                                                              const FloatImage3& reference,
                                                              const std::string& labelFile = "");

} // namespace meshseg
