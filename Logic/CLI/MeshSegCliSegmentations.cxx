#include "MeshSegCliSegmentations.h"

#include "MeshSegFileUtilities.h"
#include "MeshSegFormat.h"
#include "MeshSegLabelmapSurface.h"
#include "MeshSegLabelDescriptionFile.h"
#include "MeshSegMeshIO.h"
#include "MeshSegSegmentationFile.h"
#include "MeshSegSegmentations.h"
#include "MeshSegSurfaceComparison.h"
#include "MeshSegVolumeIO.h"

#include <itkImage.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

namespace meshseg::cli {

namespace {

std::vector<double> ValueList(const std::string& option, const std::string& text)
{
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
    values.push_back(NumberArgument(option, item));
  return values;
}

/// `labelmap MESH... --reference VOLUME --out FILE [--values V,...] [--label-file F]`
void LabelmapOfMeshes(const std::vector<std::string>& args)
{
  std::vector<std::string> meshes;
  std::string reference, out, labelFile;
  std::vector<double> values;
  for (size_t a = 0; a < args.size(); ++a)
  {
    const std::string& arg = args[a];
    if (arg == "--reference")
      reference = OptionValue(args, a);
    else if (arg == "--out")
      out = OptionValue(args, a);
    else if (arg == "--values")
      values = ValueList(arg, OptionValue(args, a));
    else if (arg == "--label-file")
      labelFile = OptionValue(args, a);
    else if (!arg.empty() && arg[0] == '-')
      throw UsageError("unexpected option '" + arg + "'");
    else
      meshes.push_back(arg);
  }
  if (meshes.empty() || reference.empty() || out.empty())
    throw UsageError("labelmap needs MESH..., --reference and --out");
  if (values.empty())
    for (size_t i = 0; i < meshes.size(); ++i)
      values.push_back(static_cast<double>(i + 1));
  if (values.size() != meshes.size())
    throw UsageError("--values needs one value per mesh (" + std::to_string(meshes.size()) + ")");
  for (double value : values)
    if (value != std::round(value) || value < 1.0 || value > 16777216.0)
      throw UsageError("--values are whole numbers from 1 to 16777216, not " + Format("%g", value));
  RequireExistingPath(reference);
  const LoadedVolume grid = ReadVolume(reference);
  std::vector<vtkSmartPointer<vtkMRMLMeshNode>> nodes;
  for (size_t i = 0; i < meshes.size(); ++i)
  {
    RequireExistingPath(meshes[i]);
    auto node = vtkSmartPointer<vtkMRMLMeshNode>::New();
    node->SetMesh(ReadSurfaceMesh(meshes[i]));
    node->SetName(std::filesystem::path(meshes[i]).stem().string());
    SegmentProperties properties;
    properties.labelValue = static_cast<int>(values[i]);
    node->SetSegmentProperties(properties);
    nodes.push_back(node);
  }
  const std::vector<const vtkMRMLMeshNode*> segments(nodes.begin(), nodes.end());
  for (const std::string& warning : SaveSegmentation(out, segments, *grid.image, labelFile))
    std::cerr << "meshseg: warning: " << warning << "\n";
  std::cout << "wrote " << out << " (" << meshes.size() << (meshes.size() == 1 ? " mesh" : " meshes");
  if (!IsSegmentationFilePath(out))
    std::cout << ", " << LabelComponentType(values) << "; labels in "
              << (labelFile.empty() ? LabelDescriptionPathFor(out) : labelFile);
  std::cout << ")\n";
}

/// The surfaces of a .seg.nrrd's segments: `mesh-from-labelmap FILE.seg.nrrd [--label N | --all]`.
void MeshesOfSegmentationFile(const std::string& input, const std::optional<double>& label, bool all,
                              const std::string& out, const LabelmapSurfaceSettings& settings)
{
  SegmentationRead read = ReadSegmentation(input, nullptr, "", settings);
  for (const std::string& warning : read.warnings)
    std::cerr << "meshseg: warning: " << warning << "\n";
  std::vector<size_t> chosen;
  for (size_t s = 0; s < read.segments.size(); ++s)
    if (all || !label || read.segments[s].properties.labelValue == *label)
      chosen.push_back(s);
  if (label && chosen.size() != 1)
    throw std::invalid_argument("'" + input + "' has " + std::to_string(chosen.size()) +
                                " segments of label value " + Format("%g", *label) + " (one per layer); use --all");
  if (!all && chosen.size() > 1)
    throw std::invalid_argument("'" + input + "' has " + std::to_string(chosen.size()) +
                                " segments: choose one with --label, or --all with --out a folder");
  if (all)
    std::filesystem::create_directories(out);
  for (size_t s : chosen)
  {
    const SegmentMesh& segment = read.segments[s];
    const std::string path = all ? (std::filesystem::path(out) / ("segment_" + std::to_string(s + 1) + ".obj")).string() : out;
    WriteSurfaceMesh(segment.mesh, path);
    std::cout << "wrote " << path << " (segment '" << segment.name << "', label " << segment.properties.labelValue
              << ": " << segment.mesh.n_faces() << " triangles)\n";
  }
}

/// `mesh-from-labelmap LABELMAP [--label N | --all] --out FILE [--target-faces N] [...]`
void MeshesOfLabelmap(const std::vector<std::string>& args)
{
  std::string input, out;
  std::optional<double> label;
  bool all = false;
  LabelmapSurfaceSettings settings;
  for (size_t a = 0; a < args.size(); ++a)
  {
    const std::string& arg = args[a];
    if (arg == "--label")
      label = NumberArgument(arg, OptionValue(args, a));
    else if (arg == "--all")
      all = true;
    else if (arg == "--out")
      out = OptionValue(args, a);
    else if (arg == "--target-faces")
      settings.targetFaces = WholeArgument(arg, OptionValue(args, a));
    else if (arg == "--target-edge-mm")
      settings.targetEdgeMm = NumberArgument(arg, OptionValue(args, a));
    else if (arg == "--smoothing-iterations")
      settings.smoothingIterations = WholeArgument(arg, OptionValue(args, a));
    else if (!arg.empty() && arg[0] == '-')
      throw UsageError("unexpected option '" + arg + "'");
    else if (input.empty())
      input = arg;
    else
      throw UsageError("unexpected argument '" + arg + "'");
  }
  if (input.empty() || out.empty())
    throw UsageError("mesh-from-labelmap needs LABELMAP and --out");
  if (label && all)
    throw UsageError("--label and --all exclude each other");
  RequireExistingPath(input);
  if (IsSegmentationFilePath(input))
    return MeshesOfSegmentationFile(input, label, all, out, settings);
  const LoadedVolume labelmap = ReadVolume(input);
  const std::vector<double> present = LabelsPresent(*labelmap.image);
  if (present.empty())
    throw std::invalid_argument("'" + input + "' has no label (every voxel is 0)");
  if (!label && !all && present.size() > 1)
    throw std::invalid_argument("'" + input + "' has " + std::to_string(present.size()) +
                                " labels: choose one with --label, or --all with --out a folder");
  std::vector<std::pair<double, LabelmapSurface>> surfaces;
  if (all)
  {
    surfaces = LabelmapToMeshes(*labelmap.image, settings);
    std::filesystem::create_directories(out);
  }
  else
  {
    const double value = label.value_or(present.front());
    surfaces.emplace_back(value, LabelmapToMesh(*labelmap.image, value, settings));
  }
  for (const auto& [value, surface] : surfaces)
  {
    const std::string path = all ? (std::filesystem::path(out) / ("label_" + Format("%g", value) + ".obj")).string() : out;
    WriteSurfaceMesh(surface.mesh, path);
    std::cout << "wrote " << path << " (label " << Format("%g", value) << ": " << surface.voxels << " voxels, "
              << surface.components << (surface.components == 1 ? " part, " : " parts, ") << surface.mesh.n_faces()
              << " triangles)\n";
  }
}

} // namespace

void AddSegmentationSubcommands(std::map<std::string, Subcommand>& commands)
{
  commands["labelmap"] = { "labelmap MESH... --reference VOLUME --out FILE [--values V1,V2,...] [--label-file F]",
                           "The meshes as a segmentation on the grid of VOLUME: the voxels whose centres lie inside\n"
                           "mesh i get value i (1, 2, ...; or --values). By OUT's extension:\n"
                           "  .seg.nrrd                 3D Slicer's segmentation, one segment per mesh (named by its\n"
                           "                            file), overlapping meshes in separate layers;\n"
                           "  .nrrd .nii .nii.gz .mha   one labelmap (where meshes overlap, the later wins) and its\n"
                           "                            ITK-SNAP label file (--label-file, or OUT's name.label.txt).",
                           LabelmapOfMeshes };
  commands["mesh-from-labelmap"] = {
    "mesh-from-labelmap LABELMAP [--label N | --all] --out FILE [--target-faces N] [--target-edge-mm E]",
    "The surface of a label as a valid mesh (closed, manifold, no self-intersection) in the labelmap's\n"
    "physical space: discrete flying edges, constrained smoothing, decimation. --label may be left out\n"
    "when the labelmap has one label; with --all, OUT is a folder: OUT/label_<N>.obj for every label.\n"
    "LABELMAP may be a .seg.nrrd: --label picks the segment of that label value, --all writes\n"
    "OUT/segment_<n>.obj for every segment that has voxels (in the file's order).\n"
    "Options:\n"
    "  --target-faces N           decimate to about N triangles (20000; 0: keep every one)\n"
    "  --target-edge-mm E         or to a mean edge of E mm\n"
    "  --smoothing-iterations K   constrained recursive-umbrella smoothing (10; 0: the voxel surface)",
    MeshesOfLabelmap };
}

void SegmentationInfo(const std::string& path, bool json)
{
  const SegmentationFile file = ReadSegmentationFile(path);
  std::vector<size_t> voxels;
  for (const SegmentDescription& s : file.segments)
  {
    size_t count = 0;
    if (!file.layers.empty() && s.extent[0] <= s.extent[1] && s.extent[2] <= s.extent[3] && s.extent[4] <= s.extent[5])
    {
      const FloatImage3& layer = *file.layers[s.layer];
      const auto size = layer.GetLargestPossibleRegion().GetSize();
      for (int k = s.extent[4]; k <= s.extent[5]; ++k)
        for (int j = s.extent[2]; j <= s.extent[3]; ++j)
        {
          const float* row = layer.GetBufferPointer() + (size_t(k) * size[1] + size_t(j)) * size[0];
          count += static_cast<size_t>(std::count(row + s.extent[0], row + s.extent[1] + 1, float(s.labelValue)));
        }
    }
    voxels.push_back(count);
  }
  auto quoted = [](const std::string& text) {
    std::string out = "\"";
    for (char c : text)
      out += (c == '"' || c == '\\') ? std::string("\\") + c : (c == '\n' ? std::string("\\n") : std::string(1, c));
    return out + "\"";
  };
  const auto* grid = file.layers.empty() ? nullptr : file.layers.front().GetPointer();
  const auto size = grid ? grid->GetLargestPossibleRegion().GetSize() : FloatImage3::SizeType{ { 0, 0, 0 } };
  if (json)
  {
    std::cout << "{\"type\": \"segmentation\", \"layers\": " << file.layers.size() << ", \"size\": [" << size[0] << ", "
              << size[1] << ", " << size[2] << "], \"segments\": [";
    for (size_t n = 0; n < file.segments.size(); ++n)
    {
      const SegmentDescription& s = file.segments[n];
      std::cout << (n ? ", " : "") << "{\"id\": " << quoted(s.id) << ", \"name\": " << quoted(s.name)
                << ", \"label_value\": " << s.labelValue << ", \"layer\": " << s.layer << ", \"voxels\": " << voxels[n]
                << ", \"color\": [" << s.color[0] << ", " << s.color[1] << ", " << s.color[2] << "]}";
    }
    std::cout << "]}\n";
    return;
  }
  std::cout << "segmentation:   " << path << "\n"
            << "size:           " << size[0] << " x " << size[1] << " x " << size[2] << " voxels, " << file.layers.size()
            << (file.layers.size() == 1 ? " layer\n" : " layers\n");
  if (grid)
    std::cout << "spacing (mm):   " << grid->GetSpacing()[0] << " x " << grid->GetSpacing()[1] << " x "
              << grid->GetSpacing()[2] << "\n";
  std::cout << "segments:       " << file.segments.size() << "\n";
  for (size_t n = 0; n < file.segments.size(); ++n)
  {
    const SegmentDescription& s = file.segments[n];
    std::cout << "  " << n << ": " << quoted(s.name) << " (ID " << quoted(s.id) << "), label " << s.labelValue
              << " in layer " << s.layer << ", " << voxels[n] << " voxels, colour " << Format("%.3g %.3g %.3g", s.color[0], s.color[1], s.color[2])
              << "\n";
  }
}

bool IsComparison(const std::vector<std::string>& args)
{
  return std::any_of(args.begin(), args.end(), [](const std::string& arg) {
    return arg == "--reference" || arg == "--labelmap" || arg == "--reference-labelmap";
  });
}

void CompareSegmentations(const std::vector<std::string>& args)
{
  std::vector<std::string> files;
  std::string reference, labelmap, referenceLabelmap;
  double tolerance = 1.0;
  bool json = false;
  for (size_t a = 0; a < args.size(); ++a)
  {
    const std::string& arg = args[a];
    if (arg == "--reference")
      reference = OptionValue(args, a);
    else if (arg == "--labelmap")
      labelmap = OptionValue(args, a);
    else if (arg == "--reference-labelmap")
      referenceLabelmap = OptionValue(args, a);
    else if (arg == "--tolerance")
      tolerance = NumberArgument(arg, OptionValue(args, a));
    else if (arg == "--json")
      json = true;
    else if (!arg.empty() && arg[0] == '-')
      throw UsageError("unexpected option '" + arg + "'");
    else
      files.push_back(arg);
  }
  SurfaceComparison c;
  if (!labelmap.empty() || !referenceLabelmap.empty())
  {
    if (labelmap.empty() || referenceLabelmap.empty() || !files.empty() || !reference.empty())
      throw UsageError("a labelmap comparison takes --labelmap L and --reference-labelmap R only");
    RequireExistingPath(labelmap);
    RequireExistingPath(referenceLabelmap);
    c = CompareLabelmaps(*ReadVolume(labelmap).image, *ReadVolume(referenceLabelmap).image, tolerance);
  }
  else
  {
    if (files.size() != 1 || reference.empty())
      throw UsageError("a mesh comparison takes one MESH and --reference MESH");
    RequireExistingPath(files[0]);
    RequireExistingPath(reference);
    c = CompareMeshes(ReadSurfaceMesh(files[0]), ReadSurfaceMesh(reference), tolerance);
  }
  const std::pair<const char*, double> figures[] = {
    { "mean_a_to_b", c.meanAToB },     { "mean_b_to_a", c.meanBToA },   { "assd", c.averageSymmetric },
    { "hausdorff", c.hausdorff },      { "hd95", c.hausdorff95 },       { "normal_deviation_deg", c.normalDeviationDegrees },
    { "tolerance", c.tolerance },      { "surface_dice", c.surfaceDice }, { "dice", c.dice },
    { "volume_a", c.volumeA },         { "volume_b", c.volumeB },       { "volume_difference", c.volumeDifference },
    { "samples_per_mm2", c.samplesPerMm2 }, { "dice_voxel_mm", c.diceVoxelMm } };
  std::cout << std::setprecision(9);
  if (json)
  {
    std::cout << "{";
    for (size_t i = 0; i < std::size(figures); ++i)
      std::cout << (i ? ", " : "") << "\"" << figures[i].first << "\": " << figures[i].second;
    std::cout << ", \"samples_a\": " << c.samplesA << ", \"samples_b\": " << c.samplesB << "}\n";
    return;
  }
  for (const auto& [name, value] : figures)
    std::cout << std::left << std::setw(24) << name << value << "\n";
  std::cout << std::left << std::setw(24) << "samples_a" << c.samplesA << "\n"
            << std::setw(24) << "samples_b" << c.samplesB << "\n";
}

} // namespace meshseg::cli
