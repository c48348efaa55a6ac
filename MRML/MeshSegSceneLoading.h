#pragma once
// Loading data into a scene (sec. 4.15.1, 5.4.1): each function reads and checks everything first
// and adds nodes only when all succeeded, in one scene batch, so that a failure leaves the scene
// as it was. Node names default to the file name without extension.

#include "MeshSegMRMLExport.h"
#include "MeshSegMeshBuilder.h"
#include "MeshSegSurfaceMesh.h"
#include "vtkMRMLMeshSegVolumeNode.h"
#include "vtkMRMLVolumeSequenceNode.h"

#include <vtkSmartPointer.h>

#include <array>
#include <string>
#include <vector>

class vtkMeshSegScene;
class vtkMRMLMeshNode;
class vtkMRMLMeshSegNode;

namespace meshseg {

/// Volumes read and checked but in no scene yet: one 3D volume, or the volumes of a 4D data set
/// and the sequence that holds them. Reading touches no scene, so it may run on a task's thread.
struct LoadedVolumeSet
{
  std::vector<vtkSmartPointer<vtkMRMLMeshSegVolumeNode>> volumes;
  vtkSmartPointer<vtkMRMLVolumeSequenceNode> sequence; ///< nullptr for one 3D volume
};

/// What MeshStudio's File > Open Volume reads: one file (a 3D volume; a 4D file is a time series
/// of its volumes) or several 3D files, one 4D data set of \p kind ("time" or "modality") in
/// their order. Throws (meshseg::DataError, std::invalid_argument) before anything is built.
MESHSEGMRML_EXPORT LoadedVolumeSet ReadVolumeFiles(const std::vector<std::string>& paths, const std::string& kind = "time");

/// Adds what ReadVolumeFiles read, in one scene batch; returns the sequence, or the volume.
MESHSEGMRML_EXPORT vtkMRMLMeshSegNode* AddVolumeSet(vtkMeshSegScene* scene, const LoadedVolumeSet& set);

/// A 3D volume file or a DICOM series folder.
MESHSEGMRML_EXPORT vtkMRMLMeshSegVolumeNode* AddVolumeFromFile(vtkMeshSegScene* scene, const std::string& path,
                                                         const std::string& name = "");

/// A 4D data set from 3D files in the given order (sec. 5.4.1: the selection order is the
/// order of the volumes). \p kind: "time" or "modality". The volumes must share one grid.
MESHSEGMRML_EXPORT vtkMRMLVolumeSequenceNode* AddVolumeSequenceFromFiles(vtkMeshSegScene* scene,
                                                                          const std::vector<std::string>& paths,
                                                                          const std::string& kind,
                                                                          const std::string& name = "");

/// A 4D data set from one 4D NRRD/NIfTI/MetaImage file.
MESHSEGMRML_EXPORT vtkMRMLVolumeSequenceNode* AddVolumeSequenceFromFile(vtkMeshSegScene* scene,
                                                                         const std::string& path,
                                                                         const std::string& kind,
                                                                         const std::string& name = "");

/// A mesh node with its display node. The report receives the mesh check's warnings.
MESHSEGMRML_EXPORT vtkMRMLMeshNode* AddMeshFromFile(vtkMeshSegScene* scene, const std::string& path,
                                                     MeshCheckReport* report = nullptr, const std::string& name = "");

/// Add a copy of an already built mesh with a display node.
MESHSEGMRML_EXPORT vtkMRMLMeshNode* AddMesh(vtkMeshSegScene* scene, const SurfaceMesh& mesh, const std::string& name);

/// Sec. 4.15.1: a single mesh loaded for a 4D data set goes into every volume. The mesh becomes
/// item \p item's mesh; every item without a mesh gets a copy (a new mesh node).
MESHSEGMRML_EXPORT void AssignMeshToSequence(vtkMeshSegScene* scene, vtkMRMLVolumeSequenceNode* sequence,
                                              vtkMRMLMeshNode* mesh, int item);

} // namespace meshseg
