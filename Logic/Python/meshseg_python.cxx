// The `meshseg` Python module (docs/scripting-api.md): a thin layer over the scene nodes and the
// logic. Every call checks its arguments and raises a Python exception with a clear message;
// a failed call leaves the scene unchanged. Every long call (file IO, conversions, the edits, edge
// detection, tracking, propagation) runs without the GIL, so other Python threads (and Dask's
// threaded workers) run meanwhile; two threads must not edit one scene at the same time.

#include "MeshSegPythonConversions.h"
#include "MeshSegVTKMessageCapture.h"
#include "MeshSegErrors.h"
#include "MeshSegFileUtilities.h"
#include "MeshSegLabelmap.h"
#include "MeshSegMeshIO.h"
#include "MeshSegQualityMetrics.h"
#include "MeshSegIcosphere.h"
#include "MeshSegNodeAdapters.h"
#include "MeshSegSceneLoading.h"
#include "MeshSegVolumeIO.h"
#include "MeshSegSelfIntersection.h"
#include "vtkSlicerMeshSegmentationLogic.h"
#include "vtkMRMLMeshDisplayNode.h"
#include "vtkMRMLMeshNode.h"
#include "vtkMRMLMeshSegNode.h"
#include "vtkMRMLMeshSegVolumeNode.h"
#include "vtkMRMLVolumeSequenceNode.h"
#include "vtkMeshSegScene.h"

#include <itkImage.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstring>
#include <optional>

namespace py = pybind11;

namespace {

using meshseg::python::Vector3;
using namespace meshseg::python;

/// Recorded operations from the dicts stop_recording returns (by way of their JSON).
std::vector<meshseg::OperationRecord> RecordsFromPython(const py::list& ops, const std::string& caller)
{
  std::vector<meshseg::OperationRecord> records;
  py::object dumps = py::module_::import("json").attr("dumps");
  for (py::handle op : ops)
  {
    if (!py::isinstance<py::dict>(op))
      throw std::invalid_argument(caller + ": every operation must be a dict as stop_recording returns them");
    records.push_back(meshseg::OperationFromJson(dumps(op).cast<std::string>()));
  }
  return records;
}

/// A binding's option: the call runs without the GIL (its arguments are converted before, its result after).
using WithoutGIL = py::call_guard<py::gil_scoped_release>;

/// What `call` returns, computed without the GIL (the logic's long operations).
template <typename Call> auto Released(Call&& call)
{
  py::gil_scoped_release release;
  return call();
}

} // namespace

PYBIND11_MODULE(_core, m)
{
  meshseg::SilenceToolkitLogging();
  m.doc() = "MeshSegmentation: deformation-based segmentation of 3D and 4D medical images.";

  static py::exception<meshseg::DataError> dataError(m, "DataError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try
    {
      if (p)
        std::rethrow_exception(p);
    }
    catch (const meshseg::FileError& error)
    {
      PyErr_SetString(error.GetReason() == meshseg::FileError::Reason::NotFound ? PyExc_FileNotFoundError : PyExc_OSError,
                      error.what());
    }
    catch (const meshseg::DataError& error)
    {
      dataError(error.what());
    }
    catch (const std::out_of_range& error)
    {
      PyErr_SetString(PyExc_ValueError, error.what()); // a slice index or item out of range is a bad value
    }
  });

  m.def("allocation_limit", &meshseg::AllocationLimit,
        "Bytes a reader may allocate for what one file declares (default: half the physical memory).");
  m.def("set_allocation_limit", &meshseg::SetAllocationLimit, py::arg("nbytes"),
        "Change the allocation limit; a file declaring more is refused with DataError before it is read.");

  m.def("count_volumes", &meshseg::CountVolumesInFile, WithoutGIL(), py::arg("path"),
        "How many 3D volumes a file holds (the items of a 4D file; 1 for a 3D file or a DICOM folder), from its\n"
        "header only.");

  py::class_<vtkMRMLMeshSegNode, Holder<vtkMRMLMeshSegNode>>(m, "Node", "A node of the scene.")
    .def_property_readonly("id", &vtkMRMLMeshSegNode::GetID)
    .def_property("name", &vtkMRMLMeshSegNode::GetName, &vtkMRMLMeshSegNode::SetName)
    .def_property_readonly("class_name", [](vtkMRMLMeshSegNode& n) { return std::string(n.GetClassName()); })
    .def("__repr__", [](vtkMRMLMeshSegNode& n) {
      return "<meshseg." + std::string(n.GetClassName()) + " id='" + n.GetID() + "' name='" + n.GetName() + "'>";
    });

  py::class_<vtkMRMLMeshSegVolumeNode, vtkMRMLMeshSegNode, Holder<vtkMRMLMeshSegVolumeNode>>(m, "VolumeNode",
                                                                     "A 3D image with float voxels.")
    .def_property_readonly("array", &VolumeArray, "Voxels as a numpy array of shape (nz, ny, nx), a copy.")
    .def_property_readonly("shape", [](vtkMRMLMeshSegVolumeNode& v) {
      const auto d = v.GetDimensions();
      return py::make_tuple(d[2], d[1], d[0]);
    }, "(nz, ny, nx), the shape of `array`.")
    .def_property_readonly("spacing", [](vtkMRMLMeshSegVolumeNode& v) { return v.GetSpacing(); }, "(x, y, z) mm")
    .def_property_readonly("origin", [](vtkMRMLMeshSegVolumeNode& v) { return v.GetOrigin(); }, "(x, y, z) mm")
    .def_property_readonly("direction", &DirectionArray, "3 x 3; column c is the direction of index axis c.")
    .def_property_readonly("component_type", &vtkMRMLMeshSegVolumeNode::GetOriginalComponentType,
                           "Pixel type of the source file, written again on save.")
    .def("index_to_physical", [](vtkMRMLMeshSegVolumeNode& v, const Vector3& ijk) { return v.IndexToPhysical(ijk); },
         py::arg("ijk"))
    .def("physical_to_index", [](vtkMRMLMeshSegVolumeNode& v, const Vector3& xyz) { return v.PhysicalToIndex(xyz); },
         py::arg("xyz"))
    .def("save", [](vtkMRMLMeshSegVolumeNode& v, const std::string& path) {
      meshseg::WriteVolume(v.GetImage(), v.GetOriginalComponentType(), path);
    }, WithoutGIL(), py::arg("path"), "Write .nrrd, .nii, .nii.gz or .mha in the original pixel type.");

  py::class_<vtkMRMLMeshDisplayNode, vtkMRMLMeshSegNode, Holder<vtkMRMLMeshDisplayNode>>(m, "MeshDisplayNode")
    .def_property("color", &vtkMRMLMeshDisplayNode::GetColor, &vtkMRMLMeshDisplayNode::SetColor)
    .def_property("opacity", &vtkMRMLMeshDisplayNode::GetOpacity, &vtkMRMLMeshDisplayNode::SetOpacity)
    .def_property("visible_3d", &vtkMRMLMeshDisplayNode::GetVisibility3D, &vtkMRMLMeshDisplayNode::SetVisibility3D)
    .def_property("visible_2d", &vtkMRMLMeshDisplayNode::GetVisibility2D, &vtkMRMLMeshDisplayNode::SetVisibility2D)
    .def_property("slice_intersection_thickness", &vtkMRMLMeshDisplayNode::GetSliceIntersectionThickness,
                  &vtkMRMLMeshDisplayNode::SetSliceIntersectionThickness);

  py::class_<vtkMRMLMeshNode, vtkMRMLMeshSegNode, Holder<vtkMRMLMeshNode>>(m, "MeshNode", "A triangle surface mesh (mm, LPS).")
    .def_property_readonly("vertices", &MeshVertices, "(N, 3) float64, a copy.")
    .def_property_readonly("faces", &MeshFaces, "(M, 3) int64 vertex indices, a copy.")
    .def("set_vertices", &SetMeshVertices, py::arg("array"), "Replace all vertex positions; shape (N, 3), finite.")
    .def_property_readonly("n_vertices", [](vtkMRMLMeshNode& n) { return n.GetMesh().n_vertices(); })
    .def_property_readonly("n_faces", [](vtkMRMLMeshNode& n) { return n.GetMesh().n_faces(); })
    .def_property_readonly("display", [](vtkMRMLMeshNode& n) { return Holder<vtkMRMLMeshDisplayNode>(n.GetDisplayNode()); })
    .def("check", [](vtkMRMLMeshNode& n) {
      meshseg::MeshCheckReport report;
      {
        py::gil_scoped_release release;
        report = meshseg::CheckSurfaceMesh(n.GetMesh());
      }
      return CheckReportToDict(report);
    },
         "dict: vertices, faces, closed, manifold, euler_characteristic, boundary_edges, zero_area_faces, warnings")
    .def("difference_to_file", [](vtkMRMLMeshNode& n, const std::string& path) {
      return meshseg::DifferenceToMeshFile(n.GetMesh(), path);
    }, WithoutGIL(), py::arg("path"),
       "'' when the file holds exactly this mesh (vertices bit for bit, triangles in order), else the first\n"
       "difference; an STL file never does (single precision, merged vertices).")
    .def("save", [](vtkMRMLMeshNode& n, const std::string& path) { meshseg::WriteSurfaceMesh(n.GetMesh(), path); },
         WithoutGIL(), py::arg("path"), "Write OBJ, STL, PLY, OFF, VTK or VTP (by extension).");

  py::class_<vtkMRMLVolumeSequenceNode, vtkMRMLMeshSegNode, Holder<vtkMRMLVolumeSequenceNode>>(
    m, "VolumeSequenceNode", "A 4D data set: volumes of one grid (time points or modalities), one mesh each.")
    .def("__len__", &vtkMRMLVolumeSequenceNode::GetNumberOfItems)
    .def("__getitem__", [](vtkMRMLVolumeSequenceNode& s, int item) {
      return Holder<vtkMRMLMeshSegVolumeNode>(s.GetVolume(NormalisedItem(s, item)));
    })
    .def_property_readonly("kind", [](vtkMRMLVolumeSequenceNode& s) {
      return std::string(vtkMRMLVolumeSequenceNode::KindName(s.GetKind()));
    })
    .def_property_readonly("index_values", [](vtkMRMLVolumeSequenceNode& s) {
      std::vector<std::string> values;
      for (int i = 0; i < s.GetNumberOfItems(); ++i)
        values.push_back(s.GetIndexValue(i));
      return values;
    })
    .def_property("current_item", &vtkMRMLVolumeSequenceNode::GetCurrentItem,
                  [](vtkMRMLVolumeSequenceNode& s, int item) { s.SetCurrentItem(NormalisedItem(s, item)); })
    .def("mesh", [](vtkMRMLVolumeSequenceNode& s, int item) {
      return Holder<vtkMRMLMeshNode>(s.GetMesh(NormalisedItem(s, item)));
    }, py::arg("item"), "The mesh of an item, or None.")
    .def("save", [](vtkMRMLVolumeSequenceNode& s, const std::string& path) {
      std::vector<const meshseg::FloatImage3*> images;
      for (int item = 0; item < s.GetNumberOfItems(); ++item)
        images.push_back(s.GetVolume(item)->GetImage());
      meshseg::WriteVolumeSeries(images, s.GetVolume(0)->GetOriginalComponentType(), path);
    }, WithoutGIL(), py::arg("path"),
       "Write the items as one 4D file (.nrrd, .nii, .nii.gz, .mha) in the first item's pixel type.");

  py::class_<vtkMeshSegScene, Holder<vtkMeshSegScene>>(m, "Scene", "The scene: owns volumes, sequences and meshes.")
    .def(py::init([] { return Holder<vtkMeshSegScene>::New(); }))
    .def("add_volume_from_file", [](vtkMeshSegScene* s, const std::string& path, const std::string& name) {
      return Holder<vtkMRMLMeshSegVolumeNode>(meshseg::AddVolumeFromFile(s, path, name));
    }, WithoutGIL(), py::arg("path"), py::arg("name") = "",
       "NRRD, NIfTI (.nii, .nii.gz), MetaImage or a DICOM series folder.")
    .def("add_volume_sequence_from_files", [](vtkMeshSegScene* s, const std::vector<std::string>& paths,
                                              const std::string& kind, const std::string& name) {
      return Holder<vtkMRMLVolumeSequenceNode>(meshseg::AddVolumeSequenceFromFiles(s, paths, kind, name));
    }, WithoutGIL(), py::arg("paths"), py::arg("kind") = "time", py::arg("name") = "",
       "3D files in the given order; kind 'time' or 'modality'. The volumes must share one grid.")
    .def("add_volume_sequence_from_file", [](vtkMeshSegScene* s, const std::string& path, const std::string& kind,
                                             const std::string& name) {
      return Holder<vtkMRMLVolumeSequenceNode>(meshseg::AddVolumeSequenceFromFile(s, path, kind, name));
    }, WithoutGIL(), py::arg("path"), py::arg("kind") = "time", py::arg("name") = "",
       "A 4D NRRD, NIfTI or MetaImage file.")
    .def("add_volume_from_array", [](vtkMeshSegScene* s, const py::array& array, const Vector3& spacing,
                                     const Vector3& origin, std::optional<py::array> direction, const std::string& name) {
      auto volume = VolumeFromArray(array, spacing, origin, direction, name);
      s->AddNode(volume);
      return volume;
    }, py::arg("array"), py::arg("spacing") = Vector3{ 1, 1, 1 }, py::arg("origin") = Vector3{ 0, 0, 0 },
       py::arg("direction") = py::none(), py::arg("name") = "Volume",
       "A volume of a (nz, ny, nx) array (a labelmap or an image made in Python); direction 3 x 3, column c\n"
       "the direction of index axis c (identity by default).")
    .def("add_mesh_from_file", [](vtkMeshSegScene* s, const std::string& path, const std::string& name) {
      meshseg::MeshCheckReport report;
      Holder<vtkMRMLMeshNode> node;
      {
        py::gil_scoped_release release;
        node = meshseg::AddMeshFromFile(s, path, &report, name);
      }
      for (const std::string& warning : report.warnings) // e.g. degenerate triangles dropped, an open mesh
        if (PyErr_WarnEx(PyExc_UserWarning, ("'" + path + "': " + warning).c_str(), 1) != 0)
          throw py::error_already_set();
      return node;
    }, py::arg("path"), py::arg("name") = "",
       "OBJ, STL, PLY, OFF, VTK or VTP. What the reader repaired or found (dropped degenerate triangles, an open "
       "mesh) is reported as a UserWarning.")
    .def("add_icosphere", [](vtkMeshSegScene* s, const Vector3& center, double radius, int subdivisions,
                             const std::string& name) {
      return Holder<vtkMRMLMeshNode>(meshseg::AddIcosphere(s, center, radius, subdivisions, name));
    }, WithoutGIL(), py::arg("center") = Vector3{ 0, 0, 0 }, py::arg("radius") = 10.0, py::arg("subdivisions") = 5,
       py::arg("name") = "Sphere", "Icosphere start mesh: 20 * 4^subdivisions triangles (5 -> 20480).")
    .def("set_sequence_mesh", [](vtkMeshSegScene* s, vtkMRMLVolumeSequenceNode* sequence, vtkMRMLMeshNode* mesh, int item) {
      meshseg::AssignMeshToSequence(s, sequence, mesh, item);
    }, py::arg("sequence"), py::arg("mesh"), py::arg("item") = 0,
       "Make mesh the item's mesh; items without a mesh get a copy (sec. 4.15.1).")
    .def_property_readonly("nodes", [](vtkMeshSegScene* s) {
      std::vector<Holder<vtkMRMLMeshSegNode>> nodes;
      for (vtkMRMLMeshSegNode* node : s->GetNodes())
        nodes.emplace_back(node);
      return nodes;
    })
    .def("__len__", &vtkMeshSegScene::GetNumberOfNodes)
    .def("get_node", [](vtkMeshSegScene* s, const std::string& id) { return Holder<vtkMRMLMeshSegNode>(s->GetNodeByID(id)); },
         py::arg("id"), "The node with this ID, or None.")
    .def("nodes_by_name", [](vtkMeshSegScene* s, const std::string& name) {
      std::vector<Holder<vtkMRMLMeshSegNode>> nodes;
      for (vtkMRMLMeshSegNode* node : s->GetNodesByName(name))
        nodes.emplace_back(node);
      return nodes;
    }, py::arg("name"))
    .def("nodes_by_class", [](vtkMeshSegScene* s, const std::string& className) {
      std::vector<Holder<vtkMRMLMeshSegNode>> nodes;
      for (vtkMRMLMeshSegNode* node : s->GetNodesByClass(className))
        nodes.emplace_back(node);
      return nodes;
    }, py::arg("class_name"), "e.g. 'vtkMRMLMeshNode'")
    .def("remove_node", [](vtkMeshSegScene* s, vtkMRMLMeshSegNode* node) { s->RemoveNode(node); }, py::arg("node"))
    .def("add_node", [](vtkMeshSegScene* s, vtkMRMLMeshSegNode* node) {
      if (!node || node->GetScene())
        throw py::value_error("add_node: the node is missing or in a scene already");
      if (auto* mesh = vtkMRMLMeshNode::SafeDownCast(node))
        return Holder<vtkMRMLMeshSegNode>(meshseg::AddMesh(s, mesh->GetMesh(), mesh->GetName())); // with its display
      s->AddNode(node);
      return Holder<vtkMRMLMeshSegNode>(node);
    }, py::arg("node"), "Add a node made outside a scene (labelmap.from_meshes); returns the node in the scene.")
    .def("save", &vtkMeshSegScene::Save, WithoutGIL(), py::arg("path"),
         "Scene file (XML) with its data files beside it.")
    .def("import_file", &vtkMeshSegScene::Import, WithoutGIL(), py::arg("path"), "Add the nodes of a scene file.")
    .def_property_readonly("import_warnings", &vtkMeshSegScene::GetImportWarnings,
                           "What the last load or import left out (e.g. an edge map of a changed volume).")
    .def_static("load", [](const std::string& path) {
      auto scene = Holder<vtkMeshSegScene>::New();
      scene->Import(path);
      return scene;
    }, WithoutGIL(), py::arg("path"), "A new scene read from a scene file.");

  py::module_ metrics = m.def_submodule("metrics", "Mesh quality figures (sec. 6.2.3).");
  metrics.def("quality", [](vtkMRMLMeshNode* mesh) {
    if (!mesh)
      throw py::value_error("quality: no mesh");
    meshseg::MeshQuality figures;
    size_t selfIntersections = 0;
    {
      py::gil_scoped_release release;
      figures = meshseg::MeasureQuality(mesh->GetMesh());
      selfIntersections = meshseg::CountSelfIntersections(mesh->GetMesh());
    }
    py::dict quality = QualityToDict(figures);
    quality["self_intersections"] = selfIntersections;
    return quality;
  }, py::arg("mesh"),
     "dict: smoothness (mm), gaussian_curvature (1/mm^2), mean_curvature (1/mm), min_angle_deg; each a\n"
     "dict(median=, mean=, p95=, max=). Curvatures after Meyer et al., signed; border vertices left out.\n"
     "self_intersections: pairs of triangles that share no vertex and intersect.");
  metrics.def("self_intersections", [](vtkMRMLMeshNode* mesh) {
    if (!mesh)
      throw py::value_error("self_intersections: no mesh");
    return meshseg::CountSelfIntersections(mesh->GetMesh());
  }, WithoutGIL(), py::arg("mesh"), "Pairs of triangles that share no vertex and intersect (touching counts).");

  metrics.def("dice", [](py::object a, py::object b) {
    auto mask = [](py::object x) {
      if (py::isinstance<vtkMRMLMeshSegVolumeNode>(x))
        x = VolumeArray(*x.cast<vtkMRMLMeshSegVolumeNode*>());
      return py::array_t<double, py::array::c_style | py::array::forcecast>(x);
    };
    const auto first = mask(a), second = mask(b);
    if (first.ndim() != second.ndim() || !std::equal(first.shape(), first.shape() + first.ndim(), second.shape()))
      throw py::value_error("dice: the two labelmaps differ in shape");
    const double* p = first.data();
    const double* q = second.data();
    size_t both = 0, sum = 0;
    for (py::ssize_t i = 0; i < first.size(); ++i)
    {
      both += p[i] != 0.0 && q[i] != 0.0;
      sum += (p[i] != 0.0) + (q[i] != 0.0);
    }
    return sum == 0 ? 1.0 : 2.0 * static_cast<double>(both) / static_cast<double>(sum);
  }, py::arg("label_a"), py::arg("label_b"),
     "2 |A and B| / (|A| + |B|) of two labelmaps (VolumeNodes or arrays of one shape; nonzero = inside).");

  py::module_ labelmap = m.def_submodule("labelmap", "Labelmaps to meshes and back.");
  BindSegmentations(m, labelmap, metrics);
  labelmap.def("from_mesh", [](vtkMRMLMeshNode* mesh, vtkMRMLMeshSegVolumeNode* reference) {
    if (!mesh || !reference)
      throw py::value_error("from_mesh: needs a mesh and a reference volume");
    auto label = Holder<vtkMRMLMeshSegVolumeNode>::New();
    label->SetImage(meshseg::MeshToLabelmap(mesh->GetMesh(), *reference));
    label->SetOriginalComponentType("unsigned_char");
    label->SetName(mesh->GetName() + " labelmap");
    return label;
  }, WithoutGIL(), py::arg("mesh"), py::arg("reference_volume"),
     "VolumeNode on the reference's grid: 1 where the voxel centre is inside the closed mesh, else 0.");

  using Logic = vtkSlicerMeshSegmentationLogic;
  py::class_<Logic, Holder<Logic>>(m, "Logic", "Applies the thesis' operations to a scene; owns undo and redo.")
    .def(py::init([](vtkMeshSegScene* scene) {
      auto logic = Holder<Logic>::New();
      logic->SetScene(scene);
      return logic;
    }), py::arg("scene"))
    .def("set_active", [](Logic& l, vtkMRMLMeshNode* mesh, py::object volume, int item) {
      if (py::isinstance<vtkMRMLVolumeSequenceNode>(volume))
        l.SetActive(mesh, volume.cast<vtkMRMLVolumeSequenceNode*>(), item);
      else
        l.SetActive(mesh, volume.cast<vtkMRMLMeshSegVolumeNode*>());
    }, py::arg("mesh"), py::arg("volume"), py::arg("item") = 0,
       "Edit mesh on a volume, or on item `item` of a sequence (items without a mesh get a copy).")
    .def("set_active_volume", [](Logic& l, vtkMRMLMeshSegVolumeNode* volume) { l.SetActiveVolume(volume); },
         py::arg("volume"), "A bare start: the volume becomes active with no mesh yet (then grow_from_click adds one).")
    .def_property_readonly("active_mesh", [](Logic& l) { return Holder<vtkMRMLMeshNode>(l.GetActiveMesh()); })
    .def_property_readonly("active_volume", [](Logic& l) { return Holder<vtkMRMLMeshSegVolumeNode>(l.GetActiveVolume()); })
    .def("slice_cut", [](Logic& l, int axis, int index) {
      const meshseg::SliceCut cut = l.CutSlice(axis, index);
      py::list polylines;
      for (size_t i = 0; i < cut.polylines.size(); ++i)
      {
        const auto positions = cut.PolylinePositions(static_cast<int>(i));
        py::array_t<double> array({ static_cast<py::ssize_t>(positions.size()), py::ssize_t(3) });
        auto out = array.mutable_unchecked<2>();
        for (size_t p = 0; p < positions.size(); ++p)
          for (int d = 0; d < 3; ++d)
            out(p, d) = positions[p][d];
        polylines.append(array);
      }
      return polylines;
    }, py::arg("axis"), py::arg("index"), "Ordered polylines of the cut, (K, 3) arrays; closed ones repeat no point.")
    .def("deform", [](Logic& l, int axis, int index, const Vector3& press, const Vector3& release, const py::object& kernel,
                      const std::string& method, const std::string& attenuation, bool stickyEdges, bool autoSmooth,
                      bool keepResolution) {
      const double kernelSize = KernelSizeArgument(l, kernel, (ToVec3(release) - ToVec3(press)).norm());
      const auto settings = Settings(kernelSize, method, attenuation, stickyEdges, autoSmooth, keepResolution);
      return DeformResultToDict(
        Released([&] { return l.Deform(axis, index, ToVec3(press), ToVec3(release), settings); }));
    }, py::arg("axis"), py::arg("index"), py::arg("press"), py::arg("release"), py::arg("kernel_size"),
       py::arg("method") = "simple", py::arg("attenuation") = "gauss", py::arg("sticky_edges") = true,
       py::arg("auto_smooth") = true, py::arg("keep_resolution") = false,
       "One deformation: the cut point nearest to press is the centre, dropped at release (sec. 4.7, 5.4.3);\n"
       "kernel_size in mm, or 'auto' (it follows the mesh's size and the drag's length, as kernel_size()).\n"
       "then Sticky Edges (sec. 4.8; the edges are detected first if the volume has none yet), the\n"
       "automatic smoothing of the area's vertices whose curvature normal exceeds 0.3 /mm (sec. 4.15.1)\n"
       "and the refinement of the area's stretched triangles (keep_resolution). Every stage passes the\n"
       "self-intersection guard. -> dict(moved, label, centre, snapped, smoothing_passes, edges_recomputed,\n"
       "self_intersections_prevented, scaled_to, refinement_splits, kernel_size)")
    .def("begin_drag", [](Logic& l, int axis, int index, const Vector3& press, const py::object& kernel, const std::string& method,
                          const std::string& attenuation, bool stickyEdges, bool autoSmooth, bool keepResolution) {
      const double kernelSize = KernelSizeArgument(l, kernel, std::nullopt);
      const auto settings = Settings(kernelSize, method, attenuation, stickyEdges, autoSmooth, keepResolution);
      py::gil_scoped_release release;
      l.BeginDrag(axis, index, ToVec3(press), settings);
    }, py::arg("axis"), py::arg("index"), py::arg("press"), py::arg("kernel_size"), py::arg("method") = "simple",
       py::arg("attenuation") = "gauss", py::arg("sticky_edges") = true, py::arg("auto_smooth") = true,
       py::arg("keep_resolution") = false)
    .def("deform_to_outline", [](Logic& l, int axis, int index, const std::vector<Vector3>& points, const py::object& kernel,
                                 bool closed, const std::string& attenuation) {
      std::vector<meshseg::Vec3> outline;
      for (const Vector3& p : points)
        outline.push_back(ToVec3(p));
      std::optional<double> kernelSize;
      if (!(py::isinstance<py::str>(kernel) && kernel.cast<std::string>() == "auto"))
        kernelSize = KernelSizeArgument(l, kernel, std::nullopt);
      const auto falloff = meshseg::AttenuationFromName(attenuation);
      vtkSlicerMeshSegmentationLogic::OutlineResult result;
      {
        py::gil_scoped_release release;
        result = l.DeformToOutline(axis, index, outline, closed, kernelSize, falloff);
      }
      py::dict d;
      d["label"] = result.label;
      d["moved"] = result.moved;
      d["matched"] = result.matched;
      d["constrained"] = result.constrained;
      d["kernel_size"] = result.kernelSize;
      d["largest_move"] = result.largestMove;
      d["self_intersections_prevented"] = result.selfIntersectionsPrevented;
      d["scaled_to"] = result.scaledTo;
      d["edges_recomputed"] = result.edgesRecomputed;
      return d;
    }, py::arg("axis"), py::arg("index"), py::arg("points"), py::arg("kernel_size") = "auto", py::arg("closed") = true,
       py::arg("attenuation") = "gauss",
       "The cut of slice (axis, index) follows the drawn polyline (points: (K, 3) positions, projected onto the\n"
       "slice): closed, the whole loop nearest to it; open, the part between the line's ends. The surface around\n"
       "follows with the kernel's falloff (kernel_size mm, or 'auto': from the mesh's size and the largest move).\n"
       "One undo step, guarded, recorded and propagated as a drag. -> dict(label, moved, matched, constrained,\n"
       "kernel_size, largest_move, self_intersections_prevented, scaled_to, edges_recomputed)")
    .def("kernel_size", [](Logic& l, std::optional<double> dragLength) { return l.AutoKernelSize(dragLength); },
         py::arg("drag_length") = py::none(),
         "The kernel (mm) that kernel_size='auto' takes for a drag of this length on the active mesh: it follows\n"
         "the mesh's thickness scale R = 3V/A, clamp(2.5 * drag, 0.35 R, R), and 0.5 R without a drag.")
    .def("update_drag", [](Logic& l, const Vector3& release) { return l.UpdateDrag(ToVec3(release)); },
         WithoutGIL(), py::arg("release"))
    .def("end_drag", [](Logic& l) {
      return DeformResultToDict(Released([&] { return l.EndDrag(); }));
    })
    .def("detect_edges", [](Logic& l, const std::string& method, int kernelSize, double sigma, double zeroCrossing,
                            std::optional<double> upper, std::optional<double> lower, bool edgePreserving) {
      meshseg::EdgeDetectionSettings settings;
      settings.method = method;
      settings.kernelSize = kernelSize;
      settings.sigma = sigma;
      settings.zeroCrossingThreshold = zeroCrossing;
      settings.cannyUpper = upper;
      settings.cannyLower = lower;
      settings.edgePreservingSmoothing = edgePreserving;
      vtkSlicerMeshSegmentationLogic::EdgeResult result;
      {
        py::gil_scoped_release release;
        result = l.DetectEdges(settings);
      }
      py::dict d;
      d["edge_voxels"] = result.edgeVoxels;
      d["classes"] = result.classes;
      d["bbox"] = result.box;
      d["seconds"] = result.seconds;
      d["method"] = result.method;
      return d;
    }, py::arg("method") = "log", py::arg("kernel_size") = 7, py::arg("sigma") = 2.3,
       py::arg("zero_crossing_threshold") = 0.05, py::arg("canny_upper") = py::none(), py::arg("canny_lower") = py::none(),
       py::arg("edge_preserving") = false,
       "Edges of the active volume around the active mesh (sec. 4.3-4.5); bbox = (i0, i1, j0, j1, k0, k1).")
    .def("cancel_drag", &Logic::CancelDrag, WithoutGIL())
    .def("smooth", [](Logic& l, const std::string& method, int iterations, std::optional<std::vector<int>> vertices) {
      if (vertices && vertices->empty())
        throw py::value_error("smooth: the vertex list is empty (pass None for the whole mesh)");
      const auto smoothing = meshseg::SmoothingMethodFromName(method);
      return OptimisationResultToDict(Released([&] {
        return l.Smooth(smoothing, iterations, vertices ? *vertices : std::vector<int>());
      }));
    }, py::arg("method") = "recursive_umbrella", py::arg("iterations") = 1, py::arg("vertices") = py::none(),
       "Smooth the vertices, or the whole mesh (sec. 4.12): 'recursive_umbrella', 'umbrella' or 'barycentre'.")
    .def("subdivide", [](Logic& l, std::optional<std::vector<int>> faces, bool uniform) {
      if (faces && faces->empty())
        throw py::value_error("subdivide: the face list is empty (pass None for the whole-mesh criterion)");
      return OptimisationResultToDict(
        Released([&] { return l.Subdivide(faces ? *faces : std::vector<int>(), uniform); }));
    }, py::arg("faces") = py::none(), py::arg("uniform") = false,
       "Adaptive sqrt(3) subdivision of the marked faces and their neighbours (sec. 4.10.2); None: the\n"
       "whole-mesh criterion (edges sharper than 40 degrees, at most 5 steps, sec. 4.15.3);\n"
       "uniform=True: one uniform step (sec. 4.10.1). Old vertices keep their indices.\n"
       "Returns dict(label, vertices_before, vertices_after, faces_before, faces_after, moved, steps);\n"
       "when nothing changed the label is empty and no undo step is made (as for every optimisation).")
    .def("decimate", [](Logic& l, double threshold) {
      return OptimisationResultToDict(Released([&] { return l.Decimate(threshold); }));
    },
         py::arg("threshold") = meshseg::DefaultDecimationThreshold,
         "Decimation after Hussain et al. (sec. 4.11); threshold on the visual importance. Indices change.")
    .def("interpolate", [](Logic& l, int vertex, const std::vector<int>& sampling) {
      return OptimisationResultToDict(Released([&] { return l.Interpolate(vertex, sampling); }));
    }, py::arg("vertex"), py::arg("sampling_vertices"),
       "Move the vertex towards its sampling vertices' weighted mean (sec. 4.9, eq. 4.11-4.13).")
    .def("set_mesh_from_labelmap", [](Logic& l, vtkMRMLMeshSegVolumeNode* labelmap, double label, int targetFaces,
                                      std::optional<double> targetEdgeMm, int smoothingIterations) {
      return l.SetMeshFromLabelmap(labelmap, label, SurfaceSettings(targetFaces, targetEdgeMm, smoothingIterations));
    }, WithoutGIL(), py::arg("label_volume"), py::arg("label") = 1.0, py::arg("target_faces") = 20000,
       py::arg("target_edge_mm") = py::none(), py::arg("smoothing_iterations") = 10,
       "Replace the active mesh by the surface of a label (as labelmap.to_mesh makes it): one undo step;\n"
       "returns its label.")
    .def("grow_from_click", [](Logic& l, const Vector3& point, std::optional<double> radius, const std::string& method) {
      return Holder<vtkMRMLMeshNode>(l.GrowFromClick(ToVec3(point), radius, meshseg::GrowingMethodFromName(method)));
    }, WithoutGIL(), py::arg("point"), py::arg("radius") = py::none(), py::arg("method") = "confidence",
       "A start mesh grown in the active volume from the clicked point (LPS, mm): the connected region whose\n"
       "intensities are like the click's (ITK's confidence-connected growing) within a box of `radius` mm (None:\n"
       "10, 20, 40 mm until the region stays inside), as a valid mesh. Replaces the active mesh (one undo step),\n"
       "or in a bare start adds a mesh node 'Grown' and makes it active. method 'geodesic': a geodesic active\n"
       "contour from the click instead. -> MeshNode. ValueError for a point\n"
       "outside the volume, RuntimeError when the region leaks past its box.")
    .def("translate", [](Logic& l, const Vector3& v) { return l.Translate(ToVec3(v)); }, WithoutGIL(),
         py::arg("vector"))
    .def("rotate", [](Logic& l, const Vector3& axis, double angle, std::optional<Vector3> center) {
      return l.Rotate(ToVec3(axis), angle, center ? std::optional<meshseg::Vec3>(ToVec3(*center)) : std::nullopt);
    }, WithoutGIL(), py::arg("axis_vector"), py::arg("angle_degrees"), py::arg("center") = py::none())
    .def("scale", [](Logic& l, double factor, std::optional<Vector3> center) {
      return l.Scale(factor, center ? std::optional<meshseg::Vec3>(ToVec3(*center)) : std::nullopt);
    }, WithoutGIL(), py::arg("factor"), py::arg("center") = py::none())
    .def("transform_from_mouse", [](Logic& l, const std::string& mode, const Vector3& press, const Vector3& current,
                                    const Vector3& viewNormal) {
      return l.TransformFromMouse(mode, ToVec3(press), ToVec3(current), ToVec3(viewNormal));
    }, py::arg("mode"), py::arg("press"), py::arg("current"), py::arg("view_normal") = Vector3{ 0, 0, 1 },
       "mode 'translate', 'rotate' or 'scale', values from the mouse as sec. 5.4.2 defines them.")
    .def("undo", [](Logic& l) {
      if (!l.CanUndo() && !l.IsDragging())
        throw py::value_error("Nothing to undo");
      l.Undo();
    }, WithoutGIL())
    .def("redo", [](Logic& l) {
      if (!l.CanRedo() && !l.IsDragging())
        throw py::value_error("Nothing to redo");
      l.Redo();
    }, WithoutGIL())
    .def_property("self_intersection_guard", &Logic::GetSelfIntersectionGuard, &Logic::SetSelfIntersectionGuard,
                  "After every operation the changed triangles are tested against the rest and the change is\n"
                  "scaled back until none intersect (on by default).")
    .def("set_stage_callback", [](Logic& l, py::object callback) {
      if (callback.is_none())
        l.SetStageCallback(nullptr);
      else
        l.SetStageCallback([callback](const std::string& stage) {
          py::gil_scoped_acquire gil; // a propagation calls it with the GIL released
          callback(stage);
        });
    }, py::arg("callback"),
       "callback(stage) runs before each stage of an operation ('deform', 'guard', 'edge detection',\n"
       "'sticky edges', 'smoothing', 'verify', ...); an exception from it aborts the operation, which\n"
       "then changes nothing. None removes it.")
    .def("can_undo", &Logic::CanUndo)
    .def("can_redo", &Logic::CanRedo)
    .def("history", &Logic::GetHistoryLabels, "Labels of the undoable steps, oldest first.")
    .def("set_history_memory_limit", [](Logic& l, size_t bytes) { l.GetUndoHistory().SetMemoryLimit(bytes); },
         py::arg("bytes"))
    .def("start_recording", &Logic::StartRecording)
    .def("stop_recording", [](Logic& l) {
      py::list records;
      for (const auto& record : l.StopRecording())
        records.append(RecordToDict(record));
      return records;
    }, "The operations since start_recording, as JSON-serialisable dicts.")
    .def("mesh_of", [](Logic& l, int item) { return Holder<vtkMRMLMeshNode>(l.MeshOf(item)); }, py::arg("item"),
         "The MeshNode of an item of the active sequence (None when it has none).")
    .def("set_mesh_to", [](Logic& l, const std::vector<int>& targets) { return l.SetMeshTo(targets); },
         WithoutGIL(), py::arg("targets"),
         "Copy the active item's mesh into those items (alg. 4.16); one undo step. Returns its label.")
    .def("replay", [](Logic& l, py::list ops) {
      const std::vector<meshseg::OperationRecord> records = RecordsFromPython(ops, "replay");
      py::gil_scoped_release release;
      std::vector<std::string> labels;
      for (size_t r = 0; r < records.size(); ++r)
        try
        {
          labels.push_back(l.ApplyRecorded(records[r]));
        }
        catch (const std::exception& error)
        {
          for (size_t undo = 0; undo < labels.size(); ++undo) // all or nothing: the applied ones undone
            l.Undo();
          throw meshseg::DataError("replay: operation " + std::to_string(r) + " (" + records[r].label +
                                   "): " + error.what());
        }
      return labels;
    }, py::arg("ops"),
       "Apply recorded operations (as stop_recording returns them) in order to the active mesh: a drag as the\n"
       "same drag in the same slice, a transformation or optimisation with its numbers (as `meshseg replay`).\n"
       "One undo step each; if one fails, those before it are undone and DataError names it. -> their labels")
    .def("propagate", [](Logic& l, py::list ops, py::object targets, bool weighted, py::object sigma, int threads) {
      const std::vector<meshseg::OperationRecord> records = RecordsFromPython(ops, "propagate");
      const std::vector<int> items = targets.is_none() ? std::vector<int>() : targets.cast<std::vector<int>>();
      const std::optional<double> s = sigma.is_none() ? std::nullopt : std::optional<double>(sigma.cast<double>());
      vtkSlicerMeshSegmentationLogic::PropagationResult result;
      {
        py::gil_scoped_release release; // the tasks run in C++; the stage callback takes the GIL back
        result = l.Propagate(records, items, weighted, s, threads);
      }
      py::dict d;
      d["label"] = result.label;
      d["items"] = result.items;
      d["applied"] = result.applied;
      d["skipped"] = result.skipped;
      d["skipped_why"] = result.skippedWhy;
      d["seconds"] = result.seconds;
      return d;
    }, py::arg("ops"), py::arg("targets") = py::none(), py::arg("weighted") = true, py::arg("sigma") = py::none(),
       py::arg("threads") = 0,
       "Replay recorded operations on other items of the active sequence (alg. 4.17, 4.19), each weighted by\n"
       "the Gaussian over the item distance (sigma in items; default a third of the items); one task per\n"
       "target on `threads` threads (0: all cores); one undo step. targets=None: every other item.\n"
       "-> dict(label, items, applied, skipped, skipped_why, seconds)")
    .def("track_mesh", [](Logic& l, py::object targets, int iterations, double smoothing, double updateSmoothing,
                          double margin, int threads) {
      const std::vector<int> items = targets.is_none() ? std::vector<int>() : targets.cast<std::vector<int>>();
      meshseg::MotionTrackingSettings settings;
      settings.iterations = iterations;
      settings.smoothing = smoothing;
      settings.updateSmoothing = updateSmoothing;
      settings.margin = margin;
      vtkSlicerMeshSegmentationLogic::TrackingResult result;
      {
        py::gil_scoped_release release; // the tasks run in C++; the stage callback takes the GIL back
        result = l.TrackMesh(items, settings, threads);
      }
      py::dict d;
      d["label"] = result.label;
      d["items"] = result.items;
      d["largest_move"] = result.largestMove;
      d["scaled_to"] = result.scaledTo;
      d["seconds"] = result.seconds;
      return d;
    }, py::arg("targets") = py::none(), py::arg("iterations") = meshseg::MotionTrackingSettings().iterations,
       py::arg("smoothing") = meshseg::MotionTrackingSettings().smoothing,
       py::arg("update_smoothing") = meshseg::MotionTrackingSettings().updateSmoothing,
       py::arg("margin") = meshseg::MotionTrackingSettings().margin, py::arg("threads") = 0,
       "Carry the active item's mesh to other time points along the image motion (diffeomorphic demons\n"
       "between the active item and each target, in the mesh's box plus `margin` mm; `smoothing`: the\n"
       "field's Gaussian, mm; `update_smoothing`: each iteration's update's Gaussian, voxels, 0: none);\n"
       "guarded against self-intersection; one undo step. Time series only.\n"
       "targets=None: every other item. -> dict(label, items, largest_move, scaled_to, seconds)");
}
