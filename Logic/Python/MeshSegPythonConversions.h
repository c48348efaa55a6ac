#pragma once
// The `meshseg` Python module's conversions between the scene's nodes, the logic's results and
// Python's numpy arrays and dicts (docs/scripting-api.md names the keys).

#include "MeshSegDeformation.h"
#include "MeshSegLabelmapSurface.h"
#include "MeshSegMeshBuilder.h"
#include "MeshSegOperation.h"
#include "MeshSegQualityMetrics.h"
#include "vtkSlicerMeshSegmentationLogic.h"

#include <vtkSmartPointer.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <optional>
#include <string>

class vtkMRMLMeshNode;
class vtkMRMLMeshSegVolumeNode;
class vtkMRMLVolumeSequenceNode;

// VTK objects are reference counted: pybind11 keeps them in vtkSmartPointer holders.
PYBIND11_DECLARE_HOLDER_TYPE(T, vtkSmartPointer<T>, true);
namespace pybind11::detail {
template <typename T> struct holder_helper<vtkSmartPointer<T>>
{
  static T* get(const vtkSmartPointer<T>& p) { return p.Get(); }
};
} // namespace pybind11::detail

namespace meshseg::python {

namespace py = pybind11;
using Vector3 = std::array<double, 3>;
template <typename T> using Holder = vtkSmartPointer<T>;

/// The labelmap and metrics functions of segmentations, the segment properties of MeshNode and
/// the Scene's segmentation files (MeshSegPythonSegmentations.cxx).
void BindSegmentations(py::module_& m, py::module_& labelmap, py::module_& metrics);
/// The settings of labelmap.to_mesh's keywords (target_edge_mm None: by faces).
meshseg::LabelmapSurfaceSettings SurfaceSettings(int targetFaces, std::optional<double> targetEdgeMm,
                                                 int smoothingIterations);

py::array_t<double> MeshVertices(const vtkMRMLMeshNode& node);
py::array_t<int64_t> MeshFaces(const vtkMRMLMeshNode& node);
void SetMeshVertices(vtkMRMLMeshNode& node, const py::array_t<double, py::array::c_style | py::array::forcecast>& array);
py::dict CheckReportToDict(const meshseg::MeshCheckReport& report);
py::array_t<float> VolumeArray(const vtkMRMLMeshSegVolumeNode& node);
/// A volume node of a (nz, ny, nx) array with this geometry (direction: 3 x 3, column c the
/// direction of index axis c); the component type is the array's when WriteVolume can write it.
/// Throws ValueError for another shape, and what ValidateImage throws.
vtkSmartPointer<vtkMRMLMeshSegVolumeNode> VolumeFromArray(const py::array& array, const Vector3& spacing,
                                                          const Vector3& origin, const std::optional<py::array>& direction,
                                                          const std::string& name);
py::array_t<double> DirectionArray(const vtkMRMLMeshSegVolumeNode& node);
int NormalisedItem(const vtkMRMLVolumeSequenceNode& sequence, int item);
meshseg::Vec3 ToVec3(const Vector3& v);
Vector3 FromVec3(const meshseg::Vec3& v);
meshseg::DeformationSettings Settings(double kernelSize, const std::string& method, const std::string& attenuation,
                                     bool stickyEdges, bool autoSmooth, bool keepResolution);
/// A kernel_size argument: a number (mm, > 0) or "auto", the logic's AutoKernelSize for the
/// drag's length (unknown at a press). Throws ValueError for anything else.
double KernelSizeArgument(const vtkSlicerMeshSegmentationLogic& logic, const py::object& kernelSize,
                          std::optional<double> dragLength);
py::dict DeformResultToDict(const vtkSlicerMeshSegmentationLogic::DeformResult& result);
py::dict OptimisationResultToDict(const vtkSlicerMeshSegmentationLogic::OptimisationResult& result);
py::dict SummaryToDict(const meshseg::Summary& s);
py::dict QualityToDict(const meshseg::MeshQuality& q);
py::dict RecordToDict(const meshseg::OperationRecord& record);

} // namespace meshseg::python
