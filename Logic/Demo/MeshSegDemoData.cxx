#include "MeshSegDemoData.h"

#include "MeshSegErrors.h"
#include "MeshSegFileUtilities.h"
#include "MeshSegIcosphere.h"
#include "MeshSegMeshIO.h"
#include "MeshSegPhantoms.h"
#include "MeshSegVolumeIO.h"

#include <itkImage.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace meshseg {

namespace {

const char* const ManifestName = "MANIFEST.txt";
std::string VolumeFile(const std::string& phantom) { return phantom + ".nrrd"; }
std::string StartSphereFile(const std::string& phantom) { return phantom + "_start_sphere.obj"; }

std::array<double, 3> Centroid(const SurfaceMesh& mesh)
{
  OpenMesh::Vec3d sum(0, 0, 0);
  for (const auto vh : mesh.vertices())
    sum += mesh.point(vh);
  sum /= static_cast<double>(mesh.n_vertices());
  return { sum[0], sum[1], sum[2] };
}

class DemoWriter
{
public:
  explicit DemoWriter(const fs::path& folder) : Folder(folder) {}

  void Volume(const FloatImage3* image, const std::string& type, const std::string& name, const std::string& what)
  {
    WriteVolume(image, type, (this->Folder / name).string());
    this->Add(name, what);
  }
  void Series(const std::vector<const FloatImage3*>& images, const std::string& type, const std::string& name,
              const std::string& what)
  {
    WriteVolumeSeries(images, type, (this->Folder / name).string());
    this->Add(name, what);
  }
  void Mesh(const SurfaceMesh& mesh, const std::string& name, const std::string& what)
  {
    WriteSurfaceMesh(mesh, (this->Folder / name).string());
    this->Add(name, what);
  }
  void Add(const std::string& name, const std::string& what)
  {
    this->Files.push_back(name);
    this->Manifest << name << "\n    " << what << "\n";
  }

  fs::path Folder;
  std::vector<std::string> Files;
  std::ostringstream Manifest;
};

void WritePhantom(DemoWriter& out, const Phantom& phantom, const std::string& description)
{
  const bool sequence = phantom.frames.size() > 1;
  std::vector<const FloatImage3*> images, labelmaps;
  for (const PhantomFrame& frame : phantom.frames)
  {
    images.push_back(frame.image);
    labelmaps.push_back(frame.labelmap);
  }
  if (!sequence)
  {
    out.Volume(images.front(), phantom.componentType, VolumeFile(phantom.name), description);
    out.Volume(labelmaps.front(), "unsigned_char", phantom.name + "_labels.nrrd", "ground truth labelmap");
  }
  else
  {
    std::string items;
    for (const PhantomFrame& frame : phantom.frames)
      items += (items.empty() ? "" : ", ") + frame.indexValue;
    out.Series(images, phantom.componentType, VolumeFile(phantom.name),
               description + " (4D, " + std::to_string(images.size()) + " volumes: " + items + ")");
    if (phantom.kind == "modality")
    {
      for (const PhantomFrame& frame : phantom.frames)
        out.Volume(frame.image, phantom.componentType, phantom.name + "_" + frame.indexValue + ".nrrd",
                   "the " + frame.indexValue + " volume alone (3D), to load as a list of files");
      out.Volume(labelmaps.front(), "unsigned_char", phantom.name + "_labels.nrrd",
                 "ground truth labelmap, shared by the registered modalities");
    }
    else
      out.Series(labelmaps, "unsigned_char", phantom.name + "_labels.nrrd", "ground truth labelmaps (4D, one per time point)");
  }

  const size_t meshFrames = phantom.kind == "modality" ? 1 : phantom.frames.size();
  for (size_t f = 0; f < meshFrames; ++f)
    for (const PhantomStructure& structure : phantom.frames[f].structures)
    {
      char suffix[16] = "";
      if (phantom.kind == "time")
        std::snprintf(suffix, sizeof(suffix), "_t%02zu", f);
      out.Mesh(structure.surface, phantom.name + "_" + structure.name + suffix + ".vtk",
               "ground truth surface of " + structure.name + " (label " + std::to_string(structure.label) + ")" +
                 (phantom.kind == "time" ? ", time point " + std::to_string(f) : ""));
    }

  for (const PhantomStructure& structure : phantom.frames.front().structures)
    if (structure.name == phantom.target)
      out.Mesh(MakeIcosphere(Centroid(structure.surface), 8.0, 5), StartSphereFile(phantom.name),
               "start mesh: an icosphere of 20480 triangles, radius 8 mm, at the centre of " + structure.name);
}

} // namespace

std::vector<std::string> WriteDemoData(const std::string& folder, const std::function<void(double)>& progress)
{
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec || !fs::is_directory(folder))
    throw FileError(FileError::Reason::Unwritable, "Cannot create folder '" + folder + "'");
  DemoWriter out{ fs::path(folder) };
  out.Manifest << "MeshSegmentation demo data: synthetic phantoms with ground truth.\n"
                  "Coordinates are millimetres in LPS; labelmaps mark voxels whose centre is inside a structure.\n\n";
  WritePhantom(out, MakeBrainTumourPhantom(),
               "3D MR-like brain phantom, 128 x 128 x 48 voxels of 0.9 x 0.9 x 2 mm: two touching structures "
               "(labels 1, 2) and a tumour with a diffuse border (label 3)");
  if (progress)
    progress(0.3);
  WritePhantom(out, MakeBeatingVentriclePhantom(25),
               "3D+T cine MR-like left ventricle, 96 x 96 x 10 voxels of 1.5 x 1.5 x 11 mm, 25 time points 0.4 s "
               "apart: cavity (label 1) and myocardium (label 2)");
  if (progress)
    progress(0.8);
  WritePhantom(out, MakeMultiModalPhantom(),
               "3D+M phantom, 96 x 96 x 64 voxels of 1 x 1 x 1.5 mm, one anatomy as CT, MR-T2 and PET on one "
               "grid: organ (label 1) and a neighbour (label 2)");
  const fs::path manifest = fs::path(folder) / ManifestName;
  WriteAtomically(manifest.string(), [&](const std::string& temporary) {
    std::ofstream file(temporary);
    file << out.Manifest.str();
    if (!file)
      throw FileError(FileError::Reason::Unwritable, "Cannot write '" + manifest.string() + "'");
  });
  out.Files.push_back(ManifestName);
  if (progress)
    progress(1.0);
  return out.Files;
}

bool HasDemoData(const std::string& folder)
{
  std::error_code ec;
  return fs::is_regular_file(fs::path(folder) / ManifestName, ec);
}

DemoDataStart DemoDataStartFiles()
{
  return { VolumeFile(BrainPhantomName), StartSphereFile(BrainPhantomName) };
}

} // namespace meshseg
