#include "MeshSegCliSegmentations.h"

#include "MeshSegFileUtilities.h"
#include "MeshSegFormat.h"
#include "MeshSegLabelmap.h"
#include "MeshSegLabelmapSurface.h"
#include "MeshSegMeshIO.h"
#include "MeshSegSurfaceComparison.h"
#include "MeshSegVolumeIO.h"

#include <itkImage.h>

#include <algorithm>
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

/// `labelmap MESH... --reference VOLUME --out FILE [--values V,...]`
void LabelmapOfMeshes(const std::vector<std::string>& args)
{
  std::vector<std::string> meshes;
  std::string reference, out;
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
  RequireExistingPath(reference);
  const LoadedVolume grid = ReadVolume(reference);
  std::vector<SurfaceMesh> read;
  for (const std::string& path : meshes)
  {
    RequireExistingPath(path);
    read.push_back(ReadSurfaceMesh(path));
  }
  std::vector<const SurfaceMesh*> surfaces;
  for (const SurfaceMesh& mesh : read)
    surfaces.push_back(&mesh);
  const FloatImage3Pointer labelmap = MeshesToLabelmap(surfaces, values, *grid.image);
  const std::string type = LabelComponentType(values);
  WriteVolume(labelmap, type, out);
  std::cout << "wrote " << out << " (" << meshes.size() << (meshes.size() == 1 ? " mesh" : " meshes") << ", " << type
            << ")\n";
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
  commands["labelmap"] = { "labelmap MESH... --reference VOLUME --out FILE [--values V1,V2,...]",
                           "One labelmap on the grid of VOLUME: the voxels whose centres lie inside mesh i get\n"
                           "value i (1, 2, ...; or --values); where meshes overlap, the later mesh wins. The file\n"
                           "type follows OUT's extension (.nrrd, .nii, .nii.gz, .mha), its voxel type the values.",
                           LabelmapOfMeshes };
  commands["mesh-from-labelmap"] = {
    "mesh-from-labelmap LABELMAP [--label N | --all] --out FILE [--target-faces N] [--target-edge-mm E]",
    "The surface of a label as a valid mesh (closed, manifold, no self-intersection) in the labelmap's\n"
    "physical space: discrete flying edges, constrained smoothing, decimation. --label may be left out\n"
    "when the labelmap has one label; with --all, OUT is a folder: OUT/label_<N>.obj for every label.\n"
    "Options:\n"
    "  --target-faces N           decimate to about N triangles (20000; 0: keep every one)\n"
    "  --target-edge-mm E         or to a mean edge of E mm\n"
    "  --smoothing-iterations K   constrained recursive-umbrella smoothing (10; 0: the voxel surface)",
    MeshesOfLabelmap };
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
