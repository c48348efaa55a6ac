// The `meshseg` module's segmentations (docs/scripting-api.md): labelmaps to meshes and back
// (MeshSegLabelmapSurface.h, MeshSegLabelmap.h) and the comparison of two segmentations
// (MeshSegSurfaceComparison.h).

#include "MeshSegFormat.h"
#include "MeshSegLabelmap.h"
#include "MeshSegLabelmapSurface.h"
#include "MeshSegPythonConversions.h"
#include "MeshSegSceneLoading.h"
#include "MeshSegSurfaceComparison.h"
#include "MeshSegVolumeIO.h"
#include "vtkMRMLMeshNode.h"
#include "vtkMRMLMeshSegVolumeNode.h"
#include "vtkMeshSegScene.h"

#include <itkImage.h>

#include <cmath>
#include <optional>

namespace meshseg::python {

namespace {

const FloatImage3& RequireLabelmap(const vtkMRMLMeshSegVolumeNode* volume, const char* what)
{
  if (!volume || !volume->HasImage())
    throw py::value_error(std::string(what) + ": needs a labelmap VolumeNode");
  return *volume->GetImage();
}

/// A mesh node of the surface: in the labelmap's scene when it is in one (with its display), else
/// on its own (scene.add_node adds it).
Holder<vtkMRMLMeshNode> MeshNodeOf(vtkMRMLMeshSegVolumeNode* labelmap, const SurfaceMesh& mesh, double label)
{
  const std::string name = labelmap->GetName() + " label " + Format("%g", label);
  if (auto* scene = vtkMeshSegScene::SafeDownCast(labelmap->GetScene()))
    return Holder<vtkMRMLMeshNode>(AddMesh(scene, mesh, name));
  auto node = Holder<vtkMRMLMeshNode>::New();
  node->SetName(name);
  node->SetMesh(mesh);
  return node;
}

py::dict ComparisonToDict(const SurfaceComparison& c)
{
  py::dict d;
  d["mean_a_to_b"] = c.meanAToB;
  d["mean_b_to_a"] = c.meanBToA;
  d["assd"] = c.averageSymmetric;
  d["hausdorff"] = c.hausdorff;
  d["hd95"] = c.hausdorff95;
  d["normal_deviation_deg"] = c.normalDeviationDegrees;
  d["tolerance"] = c.tolerance;
  d["surface_dice"] = c.surfaceDice;
  d["dice"] = c.dice;
  d["volume_a"] = c.volumeA;
  d["volume_b"] = c.volumeB;
  d["volume_difference"] = c.volumeDifference;
  d["samples_a"] = c.samplesA;
  d["samples_b"] = c.samplesB;
  d["samples_per_mm2"] = c.samplesPerMm2;
  d["dice_voxel_mm"] = c.diceVoxelMm;
  return d;
}

} // namespace

LabelmapSurfaceSettings SurfaceSettings(int targetFaces, std::optional<double> targetEdgeMm, int smoothingIterations)
{
  LabelmapSurfaceSettings settings;
  settings.targetFaces = targetFaces;
  settings.targetEdgeMm = targetEdgeMm.value_or(0.0);
  settings.smoothingIterations = smoothingIterations;
  return settings;
}

void BindSegmentations(py::module_& labelmap, py::module_& metrics)
{
  labelmap.def("to_mesh", [](vtkMRMLMeshSegVolumeNode* volume, double label, int targetFaces,
                             std::optional<double> targetEdgeMm, int smoothingIterations) {
    const FloatImage3& image = RequireLabelmap(volume, "to_mesh");
    LabelmapSurface surface;
    {
      py::gil_scoped_release release;
      surface = LabelmapToMesh(image, label, SurfaceSettings(targetFaces, targetEdgeMm, smoothingIterations));
    }
    return MeshNodeOf(volume, surface.mesh, label);
  }, py::arg("label_volume"), py::arg("label") = 1.0, py::arg("target_faces") = 20000,
     py::arg("target_edge_mm") = py::none(), py::arg("smoothing_iterations") = 10,
     "The surface of one label as a valid mesh (closed, manifold, no self-intersection) in the labelmap's\n"
     "physical space: discrete flying edges, constrained smoothing, decimation to about target_faces\n"
     "(or to a mean edge of target_edge_mm); 0 keeps every face. The mesh is added to the labelmap's scene.");
  labelmap.def("to_meshes", [](vtkMRMLMeshSegVolumeNode* volume, int targetFaces, std::optional<double> targetEdgeMm,
                               int smoothingIterations) {
    const FloatImage3& image = RequireLabelmap(volume, "to_meshes");
    const LabelmapSurfaceSettings settings = SurfaceSettings(targetFaces, targetEdgeMm, smoothingIterations);
    std::vector<std::pair<double, LabelmapSurface>> surfaces;
    {
      py::gil_scoped_release release;
      surfaces = LabelmapToMeshes(image, settings);
    }
    if (surfaces.empty())
      throw py::value_error("to_meshes: the labelmap has no label (every voxel is 0)");
    py::dict meshes;
    for (const auto& [value, surface] : surfaces)
    {
      const py::object key = value == std::round(value) ? py::object(py::int_(static_cast<long long>(value)))
                                                        : py::object(py::float_(value));
      meshes[key] = MeshNodeOf(volume, surface.mesh, value);
    }
    return meshes;
  }, py::arg("label_volume"), py::arg("target_faces") = 20000, py::arg("target_edge_mm") = py::none(),
     py::arg("smoothing_iterations") = 10, "{label: mesh} for every label present, as to_mesh makes each.");
  labelmap.def("from_meshes", [](const std::vector<vtkMRMLMeshNode*>& meshes, vtkMRMLMeshSegVolumeNode* reference,
                                 std::optional<std::vector<double>> values) {
    const FloatImage3& grid = RequireLabelmap(reference, "from_meshes");
    std::vector<const SurfaceMesh*> surfaces;
    for (const vtkMRMLMeshNode* mesh : meshes)
      surfaces.push_back(mesh ? &mesh->GetMesh() : nullptr);
    std::vector<double> labels = values.value_or(std::vector<double>());
    if (!values)
      for (size_t i = 0; i < meshes.size(); ++i)
        labels.push_back(static_cast<double>(i + 1));
    auto label = Holder<vtkMRMLMeshSegVolumeNode>::New();
    {
      py::gil_scoped_release release;
      label->SetImage(MeshesToLabelmap(surfaces, labels, grid));
    }
    label->SetOriginalComponentType(LabelComponentType(labels));
    label->SetName(reference->GetName() + " labelmap");
    return label;
  }, py::arg("meshes"), py::arg("reference_volume"), py::arg("values") = py::none(),
     "One labelmap on the reference's grid: the voxels whose centres lie inside mesh i get values[i]\n"
     "(default i + 1); where meshes overlap, the later mesh in the list wins.");

  metrics.def("compare", [](py::object a, py::object b, double tolerance, double samplesPerMm2) {
    SurfaceComparison result;
    if (py::isinstance<vtkMRMLMeshNode>(a) && py::isinstance<vtkMRMLMeshNode>(b))
    {
      const SurfaceMesh& first = a.cast<vtkMRMLMeshNode*>()->GetMesh();
      const SurfaceMesh& second = b.cast<vtkMRMLMeshNode*>()->GetMesh();
      py::gil_scoped_release release;
      result = CompareMeshes(first, second, tolerance, samplesPerMm2);
    }
    else if (py::isinstance<vtkMRMLMeshSegVolumeNode>(a) && py::isinstance<vtkMRMLMeshSegVolumeNode>(b))
    {
      const FloatImage3& first = RequireLabelmap(a.cast<vtkMRMLMeshSegVolumeNode*>(), "compare");
      const FloatImage3& second = RequireLabelmap(b.cast<vtkMRMLMeshSegVolumeNode*>(), "compare");
      py::gil_scoped_release release;
      result = CompareLabelmaps(first, second, tolerance, samplesPerMm2);
    }
    else
      throw py::value_error("compare: give two meshes or two labelmap VolumeNodes");
    return ComparisonToDict(result);
  }, py::arg("a"), py::arg("b"), py::arg("tolerance") = 1.0, py::arg("samples_per_mm2") = DefaultSamplesPerMm2,
     "Two meshes or two labelmaps (one grid, nonzero inside): mean_a_to_b, mean_b_to_a, assd, hausdorff, hd95\n"
     "(mm), normal_deviation_deg, surface_dice at tolerance (mm), dice, volume_a, volume_b (mm^3),\n"
     "volume_difference ((b - a) / a), samples_a, samples_b, samples_per_mm2, dice_voxel_mm (meshes: the\n"
     "grid of their Dice).");
}

} // namespace meshseg::python
