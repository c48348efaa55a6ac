// The `meshseg` command (docs/scripting-api.md): batch access to the module's logic.
// Each subcommand explains itself with --help; bad input exits with status 1 and one line on
// stderr, a wrong command line with status 2.

#include "MeshSegCliArguments.h"
#include "MeshSegCliBatch.h"
#include "MeshSegCliSegmentations.h"
#include "MeshSegSegmentationFile.h"
#include "MeshSegVTKMessageCapture.h"
#include "MeshSegDemoData.h"
#include "MeshSegErrors.h"
#include "MeshSegFileUtilities.h"
#include "MeshSegMeshIO.h"
#include "MeshSegOperation.h"
#include "MeshSegQualityMetrics.h"
#include "MeshSegSceneLoading.h"
#include "MeshSegSelfIntersection.h"
#include "MeshSegVolumeIO.h"
#include "vtkMRMLEdgeMapNode.h"
#include "vtkMRMLMeshNode.h"
#include "vtkMRMLVolumeSequenceNode.h"
#include "vtkMeshSegScene.h"
#include "vtkSlicerMeshSegmentationLogic.h"

#include <itkImage.h>
#include <vtkNew.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

using meshseg::cli::NumberArgument;
using meshseg::cli::OptionValue;
using meshseg::cli::Subcommand;
using meshseg::cli::UsageError;

bool IsMeshFile(const std::string& path)
{
  const auto& extensions = meshseg::SurfaceMeshFileExtensions();
  return std::find(extensions.begin(), extensions.end(), meshseg::FileExtension(path)) != extensions.end();
}

std::string Triple(const double* v)
{
  std::ostringstream out;
  out << std::setprecision(6) << v[0] << " x " << v[1] << " x " << v[2];
  return out.str();
}

void MeshInfo(const std::string& path, bool json)
{
  meshseg::MeshCheckReport report;
  const meshseg::SurfaceMesh mesh = meshseg::ReadSurfaceMesh(path, &report);
  const size_t selfIntersections = meshseg::CountSelfIntersections(mesh);
  double lower[3] = { INFINITY, INFINITY, INFINITY }, upper[3] = { -INFINITY, -INFINITY, -INFINITY };
  for (const auto vh : mesh.vertices())
    for (int d = 0; d < 3; ++d)
    {
      lower[d] = std::min(lower[d], mesh.point(vh)[d]);
      upper[d] = std::max(upper[d], mesh.point(vh)[d]);
    }
  if (json)
  {
    std::cout << "{\"type\": \"mesh\", \"vertices\": " << report.numberOfVertices << ", \"faces\": " << report.numberOfFaces
              << ", \"edges\": " << mesh.n_edges() << ", \"closed\": " << (report.closed ? "true" : "false")
              << ", \"manifold\": " << (report.manifold ? "true" : "false")
              << ", \"euler_characteristic\": " << report.eulerCharacteristic
              << ", \"boundary_edges\": " << report.numberOfBoundaryEdges
              << ", \"self_intersections\": " << selfIntersections << ", \"bounds\": [" << lower[0] << ", " << upper[0]
              << ", " << lower[1] << ", " << upper[1] << ", " << lower[2] << ", " << upper[2] << "]}\n";
    return;
  }
  std::cout << "mesh:               " << path << "\n"
            << "vertices:           " << report.numberOfVertices << "\n"
            << "faces:              " << report.numberOfFaces << "\n"
            << "edges:              " << mesh.n_edges() << "\n"
            << "closed:             " << (report.closed ? "yes" : "no") << "\n"
            << "manifold:           " << (report.manifold ? "yes" : "no") << "\n"
            << "euler:              " << report.eulerCharacteristic << "\n"
            << "self-intersections: " << selfIntersections << "\n"
            << "bounds (mm):        [" << lower[0] << ", " << upper[0] << "] [" << lower[1] << ", " << upper[1] << "] ["
            << lower[2] << ", " << upper[2] << "]\n";
  for (const auto& warning : report.warnings)
    std::cout << "warning:            " << warning << "\n";
}

void VolumeInfo(const std::string& path, bool json)
{
  std::vector<meshseg::LoadedVolume> volumes;
  if (std::filesystem::is_directory(path))
    volumes.push_back(meshseg::ReadVolume(path));
  else
    volumes = meshseg::ReadVolumeSeries(path);
  const meshseg::FloatImage3* image = volumes.front().image;
  const auto size = image->GetLargestPossibleRegion().GetSize();
  float minimum = std::numeric_limits<float>::max(), maximum = std::numeric_limits<float>::lowest();
  for (const auto& volume : volumes)
  {
    const float* voxels = volume.image->GetBufferPointer();
    const auto [lo, hi] = std::minmax_element(voxels, voxels + volume.image->GetLargestPossibleRegion().GetNumberOfPixels());
    minimum = std::min(minimum, *lo);
    maximum = std::max(maximum, *hi);
  }
  const double dims[3] = { double(size[0]), double(size[1]), double(size[2]) };
  const double* spacing = image->GetSpacing().GetDataPointer();
  const double* origin = image->GetOrigin().GetDataPointer();
  if (json)
  {
    std::cout << "{\"type\": \"volume\", \"volumes\": " << volumes.size() << ", \"size\": [" << size[0] << ", " << size[1]
              << ", " << size[2] << "], \"spacing\": [" << spacing[0] << ", " << spacing[1] << ", " << spacing[2]
              << "], \"origin\": [" << origin[0] << ", " << origin[1] << ", " << origin[2] << "], \"component_type\": \""
              << volumes.front().componentType << "\", \"range\": [" << minimum << ", " << maximum << "]}\n";
    return;
  }
  std::cout << "volume:         " << path << "\n"
            << "volumes:        " << volumes.size() << (volumes.size() > 1 ? " (4D)" : "") << "\n"
            << "size:           " << Triple(dims) << " voxels\n"
            << "spacing (mm):   " << Triple(spacing) << "\n"
            << "origin (mm):    " << Triple(origin) << "\n"
            << "direction:      ";
  for (unsigned r = 0; r < 3; ++r)
    std::cout << "[" << image->GetDirection()(r, 0) << " " << image->GetDirection()(r, 1) << " " << image->GetDirection()(r, 2)
              << "]";
  std::cout << "\n"
            << "component type: " << volumes.front().componentType << "\n"
            << "range:          " << minimum << " .. " << maximum << "\n";
}

/// `track --sequence 4D --mesh MESH --out DIR [--item I] [--threads N]`: MESH, which fits item I
/// (default 0) of a time series, carried to every other item along the image motion (Track Mesh);
/// DIR/item_<i>.obj is written for every item.
void Track(const std::vector<std::string>& args)
{
  std::string sequencePath, meshPath, out;
  double item = 0.0, threads = 0.0;
  meshseg::MotionTrackingSettings settings;
  for (size_t a = 0; a < args.size(); ++a)
  {
    const std::string& arg = args[a];
    auto value = [&]() -> const std::string& { return OptionValue(args, a); };
    if (arg == "--sequence")
      sequencePath = value();
    else if (arg == "--mesh")
      meshPath = value();
    else if (arg == "--out")
      out = value();
    else if (arg == "--item")
      item = NumberArgument(arg, value());
    else if (arg == "--threads")
      threads = NumberArgument(arg, value());
    else if (arg == "--iterations")
      settings.iterations = static_cast<int>(NumberArgument(arg, value()));
    else if (arg == "--smoothing")
      settings.smoothing = NumberArgument(arg, value());
    else if (arg == "--update-smoothing")
      settings.updateSmoothing = NumberArgument(arg, value());
    else
      throw UsageError("unexpected argument '" + arg + "'");
  }
  if (sequencePath.empty() || meshPath.empty() || out.empty())
    throw UsageError("track needs --sequence, --mesh and --out");
  if (item < 0 || item != std::floor(item) || threads < 0 || threads != std::floor(threads))
    throw UsageError("--item and --threads need whole numbers >= 0");
  vtkNew<vtkMeshSegScene> scene;
  vtkNew<vtkSlicerMeshSegmentationLogic> logic;
  logic->SetScene(scene);
  auto* sequence = meshseg::AddVolumeSequenceFromFile(scene, sequencePath, "time");
  if (item >= sequence->GetNumberOfItems())
    throw std::invalid_argument(sequencePath + " has " + std::to_string(sequence->GetNumberOfItems()) +
                                " items, no item " + std::to_string(static_cast<int>(item)));
  logic->SetActive(meshseg::AddMeshFromFile(scene, meshPath), sequence, static_cast<int>(item));
  if (sequence->GetNumberOfItems() > 1)
  {
    const auto result = logic->TrackMesh({}, settings, static_cast<int>(threads));
    std::cout << result.label << " in " << result.seconds << " s\n";
    for (size_t t = 0; t < result.items.size(); ++t)
      std::cout << "item " << result.items[t] << ": largest move " << result.largestMove[t] << " mm"
                << (result.scaledTo[t] < 1.0 ? ", scaled to " + std::to_string(result.scaledTo[t]) + " by the guard" : "")
                << "\n";
  }
  std::filesystem::create_directories(out);
  for (int i = 0; i < sequence->GetNumberOfItems(); ++i)
    meshseg::WriteSurfaceMesh(logic->MeshOf(i)->GetMesh(),
                              (std::filesystem::path(out) / ("item_" + std::to_string(i) + ".obj")).string());
  std::cout << "wrote " << sequence->GetNumberOfItems() << " meshes to " << out << "\n";
}

/// `replay OPS.json --volume V [V ...] --mesh MESH --out OUT`: the recorded operations applied in
/// order to the mesh on each volume; with several volumes, OUT_<i> is written for volume i.
/// `replay OPS.json --sequence 4D --mesh MESH --out DIR [--weighted] [--sigma S] [--threads N]`:
/// the operations replayed on the item they were recorded on, then propagated to every other item
/// (sec. 4.14, 4.15.2); DIR/item_<i>.obj is written for every item.
void Replay(const std::vector<std::string>& args)
{
  std::string operations, mesh, out, sequencePath, sigmaText, threadsText;
  bool weighted = false;
  std::vector<std::string> volumes;
  std::string* target = nullptr;
  for (const auto& arg : args)
  {
    if (arg == "--volume" || arg == "--mesh" || arg == "--out" || arg == "--sequence" || arg == "--sigma" ||
        arg == "--threads")
    {
      target = arg == "--volume" ? nullptr : arg == "--mesh" ? &mesh : arg == "--out" ? &out
             : arg == "--sequence" ? &sequencePath : arg == "--sigma" ? &sigmaText : &threadsText;
      if (arg == "--volume")
        volumes.emplace_back(); // collect from here on
      continue;
    }
    if (arg == "--weighted")
    {
      weighted = true;
      continue;
    }
    if (target)
    {
      *target = arg;
      target = nullptr;
    }
    else if (!volumes.empty())
      volumes.back().empty() ? void(volumes.back() = arg) : volumes.push_back(arg);
    else if (operations.empty())
      operations = arg;
    else
      throw UsageError("unexpected argument '" + arg + "'");
  }
  if (!volumes.empty() && volumes.back().empty())
    volumes.pop_back();
  if (operations.empty() || (volumes.empty() == sequencePath.empty()) || mesh.empty() || out.empty())
    throw UsageError("replay needs OPS.json, --volume or --sequence (one of them), --mesh and --out");
  if (sequencePath.empty() && (weighted || !sigmaText.empty() || !threadsText.empty()))
    throw UsageError("--weighted, --sigma and --threads belong to --sequence");
  meshseg::RequireExistingPath(operations);
  std::ifstream file(operations);
  const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  const std::vector<meshseg::OperationRecord> records = meshseg::OperationsFromJson(text);

  if (!sequencePath.empty())
  {
    const std::optional<double> sigma = sigmaText.empty() ? std::nullopt : std::optional<double>(NumberArgument("--sigma", sigmaText));
    const double threads = threadsText.empty() ? 0.0 : NumberArgument("--threads", threadsText);
    if (threads < 0 || threads != std::floor(threads))
      throw UsageError("--threads needs a whole number >= 0");
    vtkNew<vtkMeshSegScene> scene;
    vtkNew<vtkSlicerMeshSegmentationLogic> logic;
    logic->SetScene(scene);
    auto* sequence = meshseg::AddVolumeSequenceFromFile(scene, sequencePath, "time");
    auto* meshNode = meshseg::AddMeshFromFile(scene, mesh);
    int recordedItem = 0;
    for (const auto& record : records)
      if (record.item >= 0)
        recordedItem = record.item;
    if (recordedItem >= sequence->GetNumberOfItems())
      throw std::invalid_argument("the operations were recorded on item " + std::to_string(recordedItem) + ", but " +
                                  sequencePath + " has " + std::to_string(sequence->GetNumberOfItems()) + " items");
    logic->SetActive(meshNode, sequence, recordedItem);
    for (size_t r = 0; r < records.size(); ++r)
      try
      {
        std::cout << "item " << recordedItem << ": " << logic->ApplyRecorded(records[r]) << "\n";
      }
      catch (const std::exception& error)
      {
        throw std::runtime_error("operation " + std::to_string(r) + " on item " + std::to_string(recordedItem) + ": " +
                                 error.what());
      }
    if (sequence->GetNumberOfItems() > 1)
    {
      const auto result = logic->Propagate(records, {}, weighted, sigma, static_cast<int>(threads));
      std::cout << result.label << " in " << result.seconds << " s\n";
      for (size_t t = 0; t < result.items.size(); ++t)
        std::cout << "item " << result.items[t] << ": " << result.applied[t] << " applied, " << result.skipped[t]
                  << " left out\n";
    }
    std::filesystem::create_directories(out);
    for (int item = 0; item < sequence->GetNumberOfItems(); ++item)
    {
      const std::string path = (std::filesystem::path(out) / ("item_" + std::to_string(item) + ".obj")).string();
      meshseg::WriteSurfaceMesh(logic->MeshOf(item)->GetMesh(), path);
    }
    std::cout << "wrote " << sequence->GetNumberOfItems() << " meshes to " << out << "\n";
    return;
  }

  for (size_t v = 0; v < volumes.size(); ++v)
  {
    vtkNew<vtkMeshSegScene> scene;
    vtkNew<vtkSlicerMeshSegmentationLogic> logic;
    logic->SetScene(scene);
    auto* volume = meshseg::AddVolumeFromFile(scene, volumes[v]);
    auto* meshNode = meshseg::AddMeshFromFile(scene, mesh);
    logic->SetActive(meshNode, volume);
    for (size_t r = 0; r < records.size(); ++r)
    {
      try
      {
        std::cout << volumes[v] << ": " << logic->ApplyRecorded(records[r]) << "\n";
      }
      catch (const std::exception& error)
      {
        throw std::runtime_error("operation " + std::to_string(r) + " on '" + volumes[v] + "': " + error.what());
      }
    }
    std::string path = out;
    if (volumes.size() > 1)
    {
      const std::string extension = meshseg::FileExtension(out);
      path = out.substr(0, out.size() - extension.size()) + "_" + std::to_string(v) + extension;
    }
    meshseg::WriteSurfaceMesh(meshNode->GetMesh(), path);
    std::cout << "wrote " << path << "\n";
  }
}

/// `edges VOLUME --mesh MESH [options] --out FILE`: the edge map in the mesh's bounding box.
void Edges(const std::vector<std::string>& args)
{
  std::string volumePath, meshPath, out;
  meshseg::EdgeDetectionSettings settings;
  for (size_t a = 0; a < args.size(); ++a)
  {
    const std::string& arg = args[a];
    auto value = [&]() -> const std::string& { return OptionValue(args, a); };
    if (arg == "--mesh")
      meshPath = value();
    else if (arg == "--out")
      out = value();
    else if (arg == "--method")
      settings.method = value();
    else if (arg == "--kernel-size")
      settings.kernelSize = static_cast<int>(NumberArgument(arg, value()));
    else if (arg == "--sigma")
      settings.sigma = NumberArgument(arg, value());
    else if (arg == "--zero-crossing-threshold")
      settings.zeroCrossingThreshold = NumberArgument(arg, value());
    else if (arg == "--canny-upper")
      settings.cannyUpper = NumberArgument(arg, value());
    else if (arg == "--canny-lower")
      settings.cannyLower = NumberArgument(arg, value());
    else if (arg == "--edge-preserving")
      settings.edgePreservingSmoothing = true;
    else if (volumePath.empty() && arg.rfind("--", 0) != 0)
      volumePath = arg;
    else
      throw UsageError("unexpected argument '" + arg + "'");
  }
  if (volumePath.empty() || meshPath.empty() || out.empty())
    throw UsageError("edges needs VOLUME, --mesh and --out");
  vtkNew<vtkMeshSegScene> scene;
  vtkNew<vtkSlicerMeshSegmentationLogic> logic;
  logic->SetScene(scene);
  auto* volume = meshseg::AddVolumeFromFile(scene, volumePath);
  logic->SetActive(meshseg::AddMeshFromFile(scene, meshPath), volume);
  const auto result = logic->DetectEdges(settings);
  logic->GetEdgeMap()->WriteFile(out);
  std::cout << "wrote " << out << ": " << result.edgeVoxels << " edge voxels in " << result.classes << " classes ("
            << result.method << ", box i " << result.box[0] << "-" << result.box[1] << " j " << result.box[2] << "-"
            << result.box[3] << " k " << result.box[4] << "-" << result.box[5] << ", " << result.seconds << " s)\n";
}

/// `metrics MESH [--json]`: the quality figures of sec. 6.2.3.
void Metrics(const std::vector<std::string>& args)
{
  if (meshseg::cli::IsComparison(args))
    return meshseg::cli::CompareSegmentations(args);
  std::vector<std::string> files;
  bool json = false;
  for (const auto& arg : args)
  {
    if (arg == "--json")
      json = true;
    else if (!arg.empty() && arg[0] == '-')
      throw UsageError("unexpected option '" + arg + "'");
    else
      files.push_back(arg);
  }
  if (files.size() != 1)
    throw UsageError("metrics takes one MESH");
  meshseg::RequireExistingPath(files[0]);
  const meshseg::MeshQuality q = meshseg::MeasureQuality(meshseg::ReadSurfaceMesh(files[0]));
  const std::pair<const char*, const meshseg::Summary*> figures[] = { { "smoothness", &q.smoothness },
                                                                      { "gaussian_curvature", &q.gaussianCurvature },
                                                                      { "mean_curvature", &q.meanCurvature },
                                                                      { "min_angle_deg", &q.minAngleDegrees } };
  std::cout << std::setprecision(9);
  if (json)
  {
    std::cout << "{\"quality\": {";
    for (size_t i = 0; i < std::size(figures); ++i)
    {
      const meshseg::Summary& s = *figures[i].second;
      std::cout << (i ? ", " : "") << "\"" << figures[i].first << "\": {\"median\": " << s.median << ", \"mean\": " << s.mean
                << ", \"p95\": " << s.p95 << ", \"max\": " << s.max << "}";
    }
    std::cout << "}}\n";
    return;
  }
  const char* units[] = { "mm", "1/mm^2", "1/mm", "degrees" };
  std::cout << "mesh: " << files[0] << "\n" << std::left << std::setw(22) << "figure" << std::setw(14) << "median"
            << std::setw(14) << "mean" << std::setw(14) << "p95" << std::setw(14) << "max" << "unit\n";
  for (size_t i = 0; i < std::size(figures); ++i)
  {
    const meshseg::Summary& s = *figures[i].second;
    std::cout << std::setw(22) << figures[i].first << std::setw(14) << s.median << std::setw(14) << s.mean << std::setw(14)
              << s.p95 << std::setw(14) << s.max << units[i] << "\n";
  }
}

std::map<std::string, Subcommand> Subcommands()
{
  std::map<std::string, Subcommand> commands;
  commands["info"] = { "info FILE [--json]",
                       "Describe a volume (NRRD, NIfTI, MetaImage, DICOM folder; 3D or 4D): size, spacing, origin,\n"
                       "direction, pixel type, intensity range. Or a mesh (OBJ, STL, PLY, OFF, VTK, VTP): vertices,\n"
                       "faces, closed, manifold, Euler characteristic, self-intersections, bounds. Or a .seg.nrrd:\n"
                       "its grid, layers and segments (name, ID, label value, layer, voxels, colour).\n"
                       "--json prints one JSON object instead.",
                       [](const std::vector<std::string>& args) {
                         std::vector<std::string> files;
                         bool json = false;
                         for (const auto& arg : args)
                           (arg == "--json") ? void(json = true) : files.push_back(arg);
                         if (files.size() != 1)
                           throw UsageError("info takes one FILE");
                         meshseg::RequireExistingPath(files[0]);
                         if (meshseg::IsSegmentationFilePath(files[0]))
                           meshseg::cli::SegmentationInfo(files[0], json);
                         else
                           IsMeshFile(files[0]) ? MeshInfo(files[0], json) : VolumeInfo(files[0], json);
                       } };
  commands["demo-data"] = { "demo-data DIR",
                            "Write the synthetic demo data into DIR: a 3D MR-like brain phantom, a 3D+T beating\n"
                            "left ventricle (25 time points) and a 3D+M phantom (CT, MR-T2, PET), each with ground\n"
                            "truth labelmaps and meshes and a start sphere. DIR/MANIFEST.txt lists the files.",
                            [](const std::vector<std::string>& args) {
                              if (args.size() != 1)
                                throw UsageError("demo-data takes one DIR");
                              const auto files = meshseg::WriteDemoData(args[0]);
                              std::cout << "wrote " << files.size() << " files into " << args[0] << "\n";
                            } };
  commands["convert"] = { "convert IN OUT",
                          "Convert a mesh between OBJ, STL, PLY, OFF, VTK and VTP (by the file extensions).\n"
                          "Polygons are triangulated; the mesh is checked on reading and warnings are printed.",
                          [](const std::vector<std::string>& args) {
                            if (args.size() != 2)
                              throw UsageError("convert takes IN and OUT");
                            meshseg::MeshCheckReport report;
                            const meshseg::SurfaceMesh mesh = meshseg::ReadSurfaceMesh(args[0], &report);
                            for (const auto& warning : report.warnings)
                              std::cerr << "meshseg: warning: " << warning << "\n";
                            meshseg::WriteSurfaceMesh(mesh, args[1]);
                            std::cout << "wrote " << args[1] << " (" << mesh.n_vertices() << " vertices, " << mesh.n_faces()
                                      << " faces)\n";
                          } };
  commands["edges"] = { "edges VOLUME --mesh MESH [--method log|canny|auto] [...] --out FILE",
                        "Detect and classify the edges of VOLUME in the box 1.5 x the mesh's extent around MESH\n"
                        "(thesis sec. 4.3 to 4.5) and write the edge map (binary .edges). Options:\n"
                        "  --method log|canny|auto   (log; auto picks canny on noisy volumes)\n"
                        "  --kernel-size N --sigma S  (7, 2.3 mm)\n"
                        "  --zero-crossing-threshold Z  (0.05, LoG)\n"
                        "  --canny-upper T1 --canny-lower T2  (Canny; automatic when left out)\n"
                        "  --edge-preserving          (curvature anisotropic diffusion first)",
                        Edges };
  commands["metrics"] = { "metrics (MESH [--reference MESH] | --labelmap L --reference-labelmap R) [--tolerance T] [--json]",
                          "The mesh-quality figures of the thesis' evaluation (sec. 6.2.3): smoothness (distance\n"
                          "of each vertex to its one-ring centroid, mm), Gaussian and mean curvature (Meyer et al.,\n"
                          "signed, 1/mm^2 and 1/mm) and triangle quality (smallest angle, degrees), each as median,\n"
                          "mean, 95th percentile and maximum. --json prints one JSON object.\n"
                          "With a reference (two meshes, or two labelmaps of one grid): surface distances both\n"
                          "ways (mean, ASSD, Hausdorff, HD95, mm) on area-weighted samples (16 per mm^2 at least),\n"
                          "the normals' deviation, the normalised surface Dice at --tolerance (1 mm), Dice and\n"
                          "the volumes (docs/scripting-api.md, metrics.compare).",
                          Metrics };
  commands["replay"] = { "replay OPS.json (--volume V [V ...] | --sequence 4D) --mesh MESH --out OUT",
                         "Apply recorded operations (the JSON list Logic.stop_recording returns) in order to MESH\n"
                         "on each volume: deformations as the same drags in the same slices, transformations\n"
                         "with their numbers. With several volumes, OUT_<i> is written for volume i.\n"
                         "With --sequence 4D.nrrd: replayed on the item they were recorded on, then propagated to\n"
                         "every other item (thesis sec. 4.14): each drag starts at the point of that item's own cut\n"
                         "nearest to the recorded centre and snaps to that item's edges. OUT is a folder:\n"
                         "OUT/item_<i>.obj for every item. Options:\n"
                         "  --weighted     scale each operation by the Gaussian over the item distance\n"
                         "  --sigma S      in items (default a third of the number of items)\n"
                         "  --threads N    one task per item on N threads (default: all cores)",
                         Replay };
  commands["track"] = { "track --sequence 4D --mesh MESH --out DIR [--item I] [--threads N]",
                        "Carry MESH, which fits item I (default 0) of a time series, to every other item along the\n"
                        "image motion between them (diffeomorphic demons in the mesh's box; beyond the thesis),\n"
                        "guarded against self-intersection. OUT is a folder: OUT/item_<i>.obj for every item.\n"
                        "Options:\n"
                        "  --iterations N   demons iterations per resolution level (40)\n"
                        "  --smoothing S    the motion field's Gaussian, mm (2.5)\n"
                        "  --update-smoothing U  each iteration's update's Gaussian, voxels (4; 0: none)\n"
                        "  --threads N      one task per item on N threads (default: all cores)",
                        Track };
  meshseg::cli::AddSegmentationSubcommands(commands);
  meshseg::cli::AddBatchSubcommand(commands);
  return commands;
}

void PrintUsage(const std::map<std::string, Subcommand>& commands, std::ostream& out)
{
  out << "usage: meshseg [--allocation-limit MB] SUBCOMMAND [ARGS]\n\n"
         "Deformation-based segmentation of 3D and 4D images: batch tools.\n"
         "--allocation-limit MB: a file declaring more data is refused before it is read\n"
         "(default: half the physical memory).\n\nsubcommands:\n";
  for (const auto& [name, command] : commands)
    out << "  " << std::left << std::setw(24) << command.synopsis << "\n";
  out << "\n'meshseg SUBCOMMAND --help' explains one.\n";
}

} // namespace

int main(int argc, char* argv[])
{
  meshseg::SilenceToolkitLogging();
  const auto commands = Subcommands();
  std::vector<std::string> args(argv + 1, argv + argc);
  if (!args.empty() && args[0] == "--allocation-limit")
  {
    // How much one file may declare before a reader allocates it (docs/reliability.md).
    char* end = nullptr;
    const double megabytes = args.size() > 1 ? std::strtod(args[1].c_str(), &end) : 0.0;
    if (args.size() < 2 || end == args[1].c_str() || *end != '\0' || !(megabytes >= 1.0 && megabytes < 1e12))
    {
      std::cerr << "meshseg: error: --allocation-limit needs a number of megabytes >= 1 (see 'meshseg --help')\n";
      return 2;
    }
    meshseg::SetAllocationLimit(static_cast<size_t>(megabytes * (1 << 20)));
    args.erase(args.begin(), args.begin() + 2);
  }
  if (args.empty() || args[0] == "--help" || args[0] == "-h")
  {
    PrintUsage(commands, args.empty() ? std::cerr : std::cout);
    return args.empty() ? 2 : 0;
  }
  const auto command = commands.find(args[0]);
  if (command == commands.end())
  {
    std::cerr << "meshseg: error: unknown subcommand '" << args[0] << "' (see 'meshseg --help')\n";
    return 2;
  }
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (std::find(rest.begin(), rest.end(), "--help") != rest.end() || std::find(rest.begin(), rest.end(), "-h") != rest.end())
  {
    std::cout << "usage: meshseg " << command->second.synopsis << "\n\n" << command->second.help << "\n";
    return 0;
  }
  try
  {
    command->second.run(rest);
  }
  catch (const UsageError& error)
  {
    std::cerr << "meshseg: error: " << error.what() << " (usage: meshseg " << command->second.synopsis << ")\n";
    return 2;
  }
  catch (const std::exception& error)
  {
    std::string message = error.what();
    std::replace(message.begin(), message.end(), '\n', ' ');
    std::cerr << "meshseg: error: " << message << "\n";
    return 1;
  }
  return 0;
}
