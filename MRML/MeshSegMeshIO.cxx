#include "MeshSegMeshIO.h"

#include "MeshSegErrors.h"
#include "MeshSegFileUtilities.h"
#include "MeshSegMeshFormats.h"
#include "MeshSegPolyDataConversion.h"
#include "MeshSegVTKMessageCapture.h"


#include <vtkAlgorithm.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkPolyDataWriter.h>
#include <vtkSTLReader.h>
#include <vtkSTLWriter.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cmath>
#include <fstream>

namespace meshseg {

namespace {

vtkSmartPointer<vtkPolyData> ReadWithVTK(vtkAlgorithm* reader, const std::string& path)
{
  VTKMessageCapture messages;
  reader->Update();
  auto* output = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (messages.HasError())
    throw DataError("'" + path + "' could not be read: " + messages.FirstMessage());
  if (!output || output->GetNumberOfPoints() == 0)
    throw DataError("'" + path + "' contains no mesh vertices");
  return output;
}

} // namespace

const std::vector<std::string>& SurfaceMeshFileExtensions()
{
  static const std::vector<std::string> extensions{ ".obj", ".stl", ".ply", ".off", ".vtk", ".vtp" };
  return extensions;
}

SurfaceMesh ReadSurfaceMesh(const std::string& path, MeshCheckReport* report)
{
  RequireExistingPath(path);
  if (!std::ifstream(path))
    throw FileError(FileError::Reason::Unreadable, "Cannot open '" + path + "'");
  const std::string extension = FileExtension(path);
  vtkSmartPointer<vtkPolyData> polyData;
  if (extension == ".off")
    polyData = formats::ReadOFF(path);
  else if (extension == ".obj")
    polyData = formats::ReadOBJ(path);
  else if (extension == ".ply")
    polyData = formats::ReadPLY(path);
  else
  {
    vtkSmartPointer<vtkAlgorithm> reader;
    if (extension == ".stl")
    {
      auto stl = vtkSmartPointer<vtkSTLReader>::New();
      stl->SetFileName(path.c_str());
      stl->MergingOn();
      reader = stl;
    }
    else if (extension == ".vtk")
    {
      auto legacy = vtkSmartPointer<vtkPolyDataReader>::New();
      legacy->SetFileName(path.c_str());
      if (!legacy->IsFilePolyData())
        throw DataError("'" + path + "' is not a VTK polydata file");
      reader = legacy;
    }
    else if (extension == ".vtp")
    {
      auto xml = vtkSmartPointer<vtkXMLPolyDataReader>::New();
      xml->SetFileName(path.c_str());
      reader = xml;
    }
    else
      throw FileError(FileError::Reason::Unreadable,
                      "'" + path + "': unknown mesh file type (use .obj, .stl, .ply, .off, .vtk or .vtp)");
    polyData = ReadWithVTK(reader, path);
  }
  return PolyDataToSurfaceMesh(polyData, "'" + path + "'", report);
}

void WriteSurfaceMesh(const SurfaceMesh& mesh, const std::string& path)
{
  const std::string extension = FileExtension(path);
  const auto& known = SurfaceMeshFileExtensions();
  if (std::find(known.begin(), known.end(), extension) == known.end())
    throw FileError(FileError::Reason::Unwritable,
                    "'" + path + "': unknown mesh file type (use .obj, .stl, .ply, .off, .vtk or .vtp)");
  if (mesh.n_faces() == 0)
    throw DataError("Cannot write '" + path + "': the mesh has no faces");
  for (const auto vh : mesh.vertices())
  {
    const auto& p = mesh.point(vh);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw DataError("Cannot write '" + path + "': vertex " + std::to_string(vh.idx()) +
                      " has a non-finite coordinate");
  }

  WriteAtomically(path, [&](const std::string& temporary) {
    if (extension == ".obj")
      return formats::WriteOBJ(mesh, temporary);
    if (extension == ".off")
      return formats::WriteOFF(mesh, temporary);
    if (extension == ".ply")
      return formats::WritePLY(mesh, temporary);
    vtkSmartPointer<vtkPolyData> polyData = SurfaceMeshToPolyData(mesh);
    auto write = [&](auto* writer) {
      writer->SetFileName(temporary.c_str());
      writer->SetInputData(polyData);
      if (writer->Write() != 1)
        throw FileError(FileError::Reason::Unwritable, "Cannot write '" + path + "'");
    };
    if (extension == ".vtk")
    {
      vtkNew<vtkPolyDataWriter> writer;
      writer->SetHeader("SPACE=LPS");
      writer->SetFileTypeToBinary();
      write(writer.GetPointer());
    }
    else if (extension == ".vtp")
    {
      vtkNew<vtkXMLPolyDataWriter> writer;
      writer->SetDataModeToBinary();
      write(writer.GetPointer());
    }
    else if (extension == ".stl")
    {
      vtkNew<vtkSTLWriter> writer;
      writer->SetFileTypeToBinary();
      writer->SetHeader("MeshSegmentation mesh; millimetres, LPS");
      write(writer.GetPointer());
    }
  });
}

} // namespace meshseg
