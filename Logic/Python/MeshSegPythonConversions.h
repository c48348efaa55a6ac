#pragma once
// The `meshseg` Python module's conversions between the scene's nodes, the logic's results and
// Python's numpy arrays and dicts (docs/scripting-api.md names the keys).

#include "MeshSegDeformation.h"
#include "MeshSegMeshBuilder.h"
#include "MeshSegOperation.h"
#include "MeshSegQualityMetrics.h"
#include "vtkSlicerMeshSegmentationLogic.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <string>

class vtkMRMLMeshNode;
class vtkMRMLMeshSegVolumeNode;
class vtkMRMLVolumeSequenceNode;

namespace meshseg::python {

namespace py = pybind11;
using Vector3 = std::array<double, 3>;

py::array_t<double> MeshVertices(const vtkMRMLMeshNode& node);
py::array_t<int64_t> MeshFaces(const vtkMRMLMeshNode& node);
void SetMeshVertices(vtkMRMLMeshNode& node, const py::array_t<double, py::array::c_style | py::array::forcecast>& array);
py::dict CheckReportToDict(const meshseg::MeshCheckReport& report);
py::array_t<float> VolumeArray(const vtkMRMLMeshSegVolumeNode& node);
py::array_t<double> DirectionArray(const vtkMRMLMeshSegVolumeNode& node);
int NormalisedItem(const vtkMRMLVolumeSequenceNode& sequence, int item);
meshseg::Vec3 ToVec3(const Vector3& v);
Vector3 FromVec3(const meshseg::Vec3& v);
meshseg::DeformationSettings Settings(double kernelSize, const std::string& method, const std::string& attenuation,
                                     bool stickyEdges, bool autoSmooth, bool keepResolution);
py::dict DeformResultToDict(const vtkSlicerMeshSegmentationLogic::DeformResult& result);
py::dict OptimisationResultToDict(const vtkSlicerMeshSegmentationLogic::OptimisationResult& result);
py::dict SummaryToDict(const meshseg::Summary& s);
py::dict QualityToDict(const meshseg::MeshQuality& q);
py::dict RecordToDict(const meshseg::OperationRecord& record);

} // namespace meshseg::python
