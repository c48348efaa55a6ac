#include "MeshSegPythonConversions.h"
#include "MeshSegVolumeIO.h"

#include "vtkMRMLMeshNode.h"
#include "vtkMRMLMeshSegVolumeNode.h"
#include "vtkMRMLVolumeSequenceNode.h"

#include <itkImage.h>

#include <cstring>

namespace meshseg::python {

py::array_t<double> MeshVertices(const vtkMRMLMeshNode& node)
{
  const auto& mesh = node.GetMesh();
  py::array_t<double> result({ static_cast<py::ssize_t>(mesh.n_vertices()), py::ssize_t(3) });
  auto out = result.mutable_unchecked<2>();
  for (const auto vh : mesh.vertices())
    for (int d = 0; d < 3; ++d)
      out(vh.idx(), d) = mesh.point(vh)[d];
  return result;
}

py::array_t<int64_t> MeshFaces(const vtkMRMLMeshNode& node)
{
  const auto& mesh = node.GetMesh();
  py::array_t<int64_t> result({ static_cast<py::ssize_t>(mesh.n_faces()), py::ssize_t(3) });
  auto out = result.mutable_unchecked<2>();
  for (const auto fh : mesh.faces())
  {
    int corner = 0;
    for (const auto vh : mesh.fv_range(fh))
      out(fh.idx(), corner++) = vh.idx();
  }
  return result;
}

void SetMeshVertices(vtkMRMLMeshNode& node, const py::array_t<double, py::array::c_style | py::array::forcecast>& array)
{
  const size_t count = node.GetMesh().n_vertices();
  if (array.ndim() != 2 || array.shape(1) != 3 || array.shape(0) != static_cast<py::ssize_t>(count))
    throw std::invalid_argument("set_vertices needs an array of shape (" + std::to_string(count) + ", 3)");
  auto in = array.unchecked<2>();
  std::vector<meshseg::SurfaceMesh::Point> points(count);
  for (size_t i = 0; i < count; ++i)
    points[i] = meshseg::SurfaceMesh::Point(in(i, 0), in(i, 1), in(i, 2));
  node.SetPoints(points);
}

py::dict CheckReportToDict(const meshseg::MeshCheckReport& report)
{
  py::dict d;
  d["vertices"] = report.numberOfVertices;
  d["faces"] = report.numberOfFaces;
  d["closed"] = report.closed;
  d["manifold"] = report.manifold;
  d["euler_characteristic"] = report.eulerCharacteristic;
  d["boundary_edges"] = report.numberOfBoundaryEdges;
  d["zero_area_faces"] = report.numberOfZeroAreaFaces;
  d["warnings"] = report.warnings;
  return d;
}

py::array_t<float> VolumeArray(const vtkMRMLMeshSegVolumeNode& node)
{
  const auto dims = node.GetDimensions();
  py::array_t<float> result({ static_cast<py::ssize_t>(dims[2]), static_cast<py::ssize_t>(dims[1]),
                              static_cast<py::ssize_t>(dims[0]) });
  std::memcpy(result.mutable_data(), node.GetImage()->GetBufferPointer(), sizeof(float) * dims[0] * dims[1] * dims[2]);
  return result;
}

vtkSmartPointer<vtkMRMLMeshSegVolumeNode> VolumeFromArray(const py::array& array, const Vector3& spacing,
                                                          const Vector3& origin, const std::optional<py::array>& direction,
                                                          const std::string& name)
{
  if (array.ndim() != 3)
    throw py::value_error("add_volume_from_array: the array must have 3 dimensions (nz, ny, nx)");
  const auto voxels = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(array);
  auto image = meshseg::FloatImage3::New();
  meshseg::FloatImage3::SizeType size;
  for (int d = 0; d < 3; ++d)
    size[d] = static_cast<size_t>(array.shape(2 - d));
  image->SetRegions(size);
  image->SetSpacing(spacing.data());
  image->SetOrigin(origin.data());
  if (direction)
  {
    const auto m = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(*direction);
    if (!m || m.ndim() != 2 || m.shape(0) != 3 || m.shape(1) != 3)
      throw py::value_error("add_volume_from_array: the direction must be 3 x 3");
    meshseg::FloatImage3::DirectionType cosines;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        cosines[r][c] = m.at(r, c);
    image->SetDirection(cosines);
  }
  image->Allocate();
  std::memcpy(image->GetBufferPointer(), voxels.data(), sizeof(float) * static_cast<size_t>(voxels.size()));
  meshseg::ValidateImage(image, "add_volume_from_array");
  static const std::pair<char, const char*> types[] = { { 'B', "unsigned_char" }, { 'b', "char" },
                                                        { 'H', "unsigned_short" }, { 'h', "short" },
                                                        { 'I', "unsigned_int" }, { 'i', "int" }, { 'd', "double" } };
  std::string componentType = "float";
  for (const auto& [code, type] : types)
    if (array.dtype().char_() == code)
      componentType = type;
  auto node = vtkSmartPointer<vtkMRMLMeshSegVolumeNode>::New();
  node->SetImage(image);
  node->SetOriginalComponentType(componentType);
  node->SetName(name);
  return node;
}

py::array_t<double> DirectionArray(const vtkMRMLMeshSegVolumeNode& node)
{
  const auto m = node.GetDirection();
  py::array_t<double> result({ py::ssize_t(3), py::ssize_t(3) });
  auto out = result.mutable_unchecked<2>();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      out(r, c) = m[r][c];
  return result;
}

int NormalisedItem(const vtkMRMLVolumeSequenceNode& sequence, int item)
{
  const int n = sequence.GetNumberOfItems();
  if (item < 0)
    item += n;
  if (item < 0 || item >= n)
    throw py::index_error("sequence item " + std::to_string(item) + " is out of range (" + std::to_string(n) + " items)");
  return item;
}

meshseg::Vec3 ToVec3(const Vector3& v) { return meshseg::Vec3(v[0], v[1], v[2]); }
Vector3 FromVec3(const meshseg::Vec3& v) { return { v[0], v[1], v[2] }; }

meshseg::DeformationSettings Settings(double kernelSize, const std::string& method, const std::string& attenuation,
                                     bool stickyEdges, bool autoSmooth, bool keepResolution)
{
  meshseg::DeformationSettings settings;
  settings.stickyEdges = stickyEdges;
  settings.autoSmooth = autoSmooth;
  settings.keepResolution = keepResolution;
  settings.kernelSize = kernelSize;
  settings.method = meshseg::DeformationMethodFromName(method);
  settings.attenuation = meshseg::AttenuationFromName(attenuation);
  return settings;
}

double KernelSizeArgument(const vtkSlicerMeshSegmentationLogic& logic, const py::object& kernelSize,
                          std::optional<double> dragLength)
{
  if (py::isinstance<py::str>(kernelSize))
  {
    if (kernelSize.cast<std::string>() != "auto")
      throw py::value_error("kernel_size must be a number of mm or 'auto', got '" + kernelSize.cast<std::string>() + "'");
    return logic.AutoKernelSize(dragLength);
  }
  if (!py::isinstance<py::float_>(kernelSize) && !py::isinstance<py::int_>(kernelSize))
    throw py::value_error("kernel_size must be a number of mm or 'auto'");
  return kernelSize.cast<double>();
}

py::dict DeformResultToDict(const vtkSlicerMeshSegmentationLogic::DeformResult& result)
{
  py::dict d;
  d["kernel_size"] = result.kernelSize;
  d["moved"] = result.moved;
  d["label"] = result.label;
  d["centre"] = FromVec3(result.centre);
  d["snapped"] = result.snapped;
  d["smoothing_passes"] = result.smoothingPasses;
  d["edges_recomputed"] = result.edgesRecomputed;
  d["self_intersections_prevented"] = result.selfIntersectionsPrevented;
  d["scaled_to"] = result.scaledTo;
  d["refinement_splits"] = result.refinementSplits;
  return d;
}

py::dict OptimisationResultToDict(const vtkSlicerMeshSegmentationLogic::OptimisationResult& result)
{
  py::dict d;
  d["label"] = result.label;
  d["vertices_before"] = result.verticesBefore;
  d["vertices_after"] = result.verticesAfter;
  d["faces_before"] = result.facesBefore;
  d["faces_after"] = result.facesAfter;
  d["moved"] = result.moved;
  d["steps"] = result.steps;
  d["self_intersections_prevented"] = result.selfIntersectionsPrevented;
  d["scaled_to"] = result.scaledTo;
  return d;
}

py::dict SummaryToDict(const meshseg::Summary& s)
{
  py::dict d;
  d["median"] = s.median;
  d["mean"] = s.mean;
  d["p95"] = s.p95;
  d["max"] = s.max;
  return d;
}

py::dict QualityToDict(const meshseg::MeshQuality& q)
{
  py::dict d;
  d["smoothness"] = SummaryToDict(q.smoothness);
  d["gaussian_curvature"] = SummaryToDict(q.gaussianCurvature);
  d["mean_curvature"] = SummaryToDict(q.meanCurvature);
  d["min_angle_deg"] = SummaryToDict(q.minAngleDegrees);
  return d;
}

py::dict RecordToDict(const meshseg::OperationRecord& record)
{
  return py::module_::import("json").attr("loads")(meshseg::OperationToJson(record));
}

} // namespace meshseg::python
