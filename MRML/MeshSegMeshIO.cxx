#include "MeshSegMeshIO.h"

#include "MeshSegErrors.h"
#include "MeshSegFileUtilities.h"
#include "MeshSegMeshFormats.h"
#include "MeshSegPolyDataConversion.h"
#include "MeshSegVTKMessageCapture.h"


#include <vtkAlgorithm.h>
#include <vtkCellArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkPolyDataWriter.h>
#include <vtkSTLReader.h>
#include <vtkSTLWriter.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

namespace meshseg {

namespace fs = std::filesystem;

namespace {

vtkSmartPointer<vtkPolyData> ReadWithVTK(vtkAlgorithm* reader, const std::string& path)
{
  VTKMessageCapture messages;
  reader->Update();
  auto* output = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  // A reader's warning means the file is not what it declares (data shorter than its counts).
  if (messages.HasError() || !messages.FirstMessage().empty())
    throw DataError("'" + path + "' could not be read: " + messages.FirstMessage());
  if (!output || output->GetNumberOfPoints() == 0)
    throw DataError("'" + path + "' contains no mesh vertices");
  return output;
}

/// A legacy VTK file's declared sizes, checked against what the file can hold and the allocation
/// limit before VTK's reader allocates and walks them: the POINTS count (3 values each) and the
/// value count of each cell section (VERTICES, LINES, POLYGONS, TRIANGLE_STRIPS: "n size", in the
/// 5.1 format offsets and connectivity). An ASCII value takes at least 2 bytes ("0 "), a binary
/// one its type's size (cells at least 4). The whole file is scanned line by line, each line's
/// first 255 bytes (the keyword lines are short; a binary data block may hold no line break for
/// hundreds of megabytes, which a whole-line read would copy into memory).
void CheckLegacyDeclaredSizes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  const double fileSize = static_cast<double>(fs::file_size(path));
  char buffer[256];
  bool binary = false;
  for (long lines = 0;; ++lines)
  {
    in.getline(buffer, sizeof(buffer));
    if (in.fail() && !in.bad() && in.gcount() == static_cast<std::streamsize>(sizeof(buffer)) - 1)
    {
      in.clear(); // a longer line: its start is kept, the rest skipped
      in.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
    }
    else if (in.fail())
      break;
    const std::string line(buffer);
    if (lines == 2)
      binary = line.rfind("BINARY", 0) == 0;
    if (line.empty() || !std::isupper(static_cast<unsigned char>(line[0])))
      continue;
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "POINTS")
    {
      double count = -1.0;
      std::string type;
      words >> count >> type;
      if (!(count >= 0.0))
        throw DataError("'" + path + "': the POINTS line does not give a point count");
      static const std::map<std::string, int> sizes{ { "float", 4 }, { "double", 8 }, { "int", 4 }, { "short", 2 },
                                                     { "char", 1 }, { "long", 8 }, { "unsigned_char", 1 } };
      const auto size = sizes.find(type);
      const double remaining = fileSize - static_cast<double>(in.tellg());
      const double needed = 3.0 * count * (binary ? (size == sizes.end() ? 1 : size->second) : 2); // "0 0 0\n"
      if (needed > remaining + 1.0)
        throw DataError("'" + path + "' declares " + std::to_string(static_cast<long long>(count)) +
                        " points, more than the file holds");
      RequireAllocation(3.0 * count * sizeof(double), "'" + path + "'");
    }
    else if (keyword == "VERTICES" || keyword == "LINES" || keyword == "POLYGONS" || keyword == "TRIANGLE_STRIPS")
    {
      double cells = -1.0, values = -1.0;
      words >> cells >> values;
      if (!(cells >= 0.0) || !(values >= 0.0))
        throw DataError("'" + path + "': the " + keyword + " line does not give its counts");
      if (values * (binary ? 4.0 : 2.0) > fileSize)
        throw DataError("'" + path + "' declares " + std::to_string(static_cast<long long>(cells)) + " " +
                        keyword + " cells of " + std::to_string(static_cast<long long>(values)) +
                        " values, more than the file holds");
      RequireAllocation((cells + values) * sizeof(int64_t), "'" + path + "'");
    }
  }
}

/// A VTK XML polydata file's declared sizes (each <Piece>'s NumberOfPoints, NumberOfVerts,
/// NumberOfLines, NumberOfStrips and NumberOfPolys, up to the appended data), checked against the
/// allocation limit before VTK's reader allocates them: 3 doubles per point, and at least an
/// offset and three indices (64-bit) per cell. (Not against the file's size: compressed arrays
/// may declare far more than the file holds.)
void CheckXMLDeclaredSizes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  double bytes = 0.0;
  // Inline data holds no '<' (XML escapes it), so skipping to the next '<' skips whole arrays.
  while (in.ignore(std::numeric_limits<std::streamsize>::max(), '<'))
  {
    std::string tag;
    std::getline(in, tag, '>');
    if (tag.rfind("AppendedData", 0) == 0)
      break;
    if (tag.rfind("Piece", 0) != 0)
      continue;
    auto attribute = [&](const std::string& name) {
      const size_t found = tag.find(name + "=");
      return found == std::string::npos ? 0.0 : std::atof(tag.c_str() + found + name.size() + 2);
    };
    bytes += 3.0 * sizeof(double) * attribute("NumberOfPoints");
    for (const char* cells : { "NumberOfVerts", "NumberOfLines", "NumberOfStrips", "NumberOfPolys" })
      bytes += 4.0 * sizeof(int64_t) * attribute(cells);
    RequireAllocation(bytes, "'" + path + "'");
  }
}

/// A binary STL's triangle count (bytes 80 to 83) must fit in the file (50 bytes per triangle):
/// VTK's reader allocates the declared count first. A file whose first kilobyte is all text is
/// ASCII STL, where those bytes are just text.
void CheckBinarySTLCount(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::string head(1024, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(in.gcount()));
  const bool text = std::all_of(head.begin(), head.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return u == '\t' || u == '\n' || u == '\r' || (u >= 0x20 && u < 0x7f);
  });
  if (text || head.size() < 84)
    return;
  uint32_t count = 0;
  for (int b = 3; b >= 0; --b)
    count = (count << 8) | static_cast<unsigned char>(head[80 + b]);
  if (84.0 + 50.0 * count > static_cast<double>(fs::file_size(path)))
    throw DataError("'" + path + "' declares " + std::to_string(count) + " triangles, more than the file holds");
}

} // namespace

static SurfaceMesh ReadSurfaceMeshFile(const std::string& path, MeshCheckReport* report);

const std::vector<std::string>& SurfaceMeshFileExtensions()
{
  static const std::vector<std::string> extensions{ ".obj", ".stl", ".ply", ".off", ".vtk", ".vtp" };
  return extensions;
}

SurfaceMesh ReadSurfaceMesh(const std::string& path, MeshCheckReport* report)
{
  try
  {
    return ReadSurfaceMeshFile(path, report);
  }
  catch (const std::bad_alloc&)
  {
    throw DataError("'" + path + "' declares more data than fits in memory");
  }
  catch (const std::length_error&)
  {
    throw DataError("'" + path + "' declares more data than fits in memory");
  }
}

static vtkSmartPointer<vtkPolyData> ReadMeshPolyData(const std::string& path)
{
  RequireExistingPath(path);
  if (fs::is_directory(path))
    throw FileError(FileError::Reason::Unreadable, "'" + path + "' is a folder, not a mesh file");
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
      CheckBinarySTLCount(path);
      auto stl = vtkSmartPointer<vtkSTLReader>::New();
      stl->SetFileName(path.c_str());
      stl->MergingOn();
      reader = stl;
    }
    else if (extension == ".vtk")
    {
      auto legacy = vtkSmartPointer<vtkPolyDataReader>::New();
      legacy->SetFileName(path.c_str());
      {
        VTKMessageCapture messages;
        if (!legacy->IsFilePolyData())
          throw DataError("'" + path + "' is not a VTK polydata file");
      }
      CheckLegacyDeclaredSizes(path);
      reader = legacy;
    }
    else if (extension == ".vtp")
    {
      CheckXMLDeclaredSizes(path);
      auto xml = vtkSmartPointer<vtkXMLPolyDataReader>::New();
      xml->SetFileName(path.c_str());
      reader = xml;
    }
    else
      throw FileError(FileError::Reason::Unreadable,
                      "'" + path + "': unknown mesh file type (use .obj, .stl, .ply, .off, .vtk or .vtp)");
    polyData = ReadWithVTK(reader, path);
  }
  return polyData;
}

static SurfaceMesh ReadSurfaceMeshFile(const std::string& path, MeshCheckReport* report)
{
  return PolyDataToSurfaceMesh(ReadMeshPolyData(path), "'" + path + "'", report);
}

std::string DifferenceToMeshFile(const SurfaceMesh& mesh, const std::string& path)
{
  if (FileExtension(path) == ".stl")
    return "an STL file stores single precision and merges vertices";
  vtkSmartPointer<vtkPolyData> file;
  try
  {
    file = ReadMeshPolyData(path);
  }
  catch (const std::bad_alloc&)
  {
    throw DataError("'" + path + "' declares more data than fits in memory");
  }
  const vtkSmartPointer<vtkPolyData> expected = SurfaceMeshToPolyData(mesh);
  if (file->GetNumberOfPoints() != expected->GetNumberOfPoints())
    return std::to_string(file->GetNumberOfPoints()) + " vertices instead of " +
           std::to_string(expected->GetNumberOfPoints());
  for (vtkIdType i = 0; i < expected->GetNumberOfPoints(); ++i)
  {
    double a[3], b[3];
    file->GetPoint(i, a);
    expected->GetPoint(i, b);
    if (std::memcmp(a, b, sizeof a) != 0)
      return "vertex " + std::to_string(i) + " differs";
  }
  vtkCellArray* filePolys = file->GetPolys();
  vtkCellArray* expectedPolys = expected->GetPolys();
  if (file->GetNumberOfCells() != filePolys->GetNumberOfCells() ||
      filePolys->GetNumberOfCells() != expectedPolys->GetNumberOfCells())
    return std::to_string(file->GetNumberOfCells()) + " cells instead of " +
           std::to_string(expectedPolys->GetNumberOfCells()) + " triangles";
  vtkNew<vtkIdList> a, b;
  for (vtkIdType c = 0; c < expectedPolys->GetNumberOfCells(); ++c)
  {
    filePolys->GetCellAtId(c, a);
    expectedPolys->GetCellAtId(c, b);
    if (a->GetNumberOfIds() != b->GetNumberOfIds() ||
        !std::equal(a->begin(), a->end(), b->begin()))
      return "triangle " + std::to_string(c) + " differs";
  }
  return "";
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
    if (!IsFinite(p))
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
    // VTK's writers fill a string and the bytes are written here with every write checked: VTK
    // 9.1's XML writer aborts the process when the disk is full.
    vtkSmartPointer<vtkPolyData> polyData = SurfaceMeshToPolyData(mesh);
    VTKMessageCapture messages;
    std::string bytes;
    if (extension == ".vtk")
    {
      vtkNew<vtkPolyDataWriter> writer;
      writer->SetHeader("SPACE=LPS");
      writer->SetFileTypeToBinary();
      writer->WriteToOutputStringOn();
      writer->SetInputData(polyData);
      if (writer->Write() == 1)
        bytes = writer->GetOutputStdString();
    }
    else if (extension == ".vtp")
    {
      vtkNew<vtkXMLPolyDataWriter> writer;
      writer->SetDataModeToBinary();
      writer->WriteToOutputStringOn();
      writer->SetInputData(polyData);
      if (writer->Write() == 1)
        bytes = writer->GetOutputString();
    }
    else if (extension == ".stl")
    {
      vtkNew<vtkSTLWriter> writer;
      writer->SetFileTypeToBinary();
      writer->SetHeader("MeshSegmentation mesh; millimetres, LPS");
      writer->SetFileName(temporary.c_str());
      writer->SetInputData(polyData);
      if (writer->Write() != 1 || messages.HasError())
        throw FileError(FileError::Reason::Unwritable, "Cannot write '" + path + "': " + messages.FirstMessage());
      return;
    }
    if (bytes.empty() || messages.HasError())
      throw FileError(FileError::Reason::Unwritable, "Cannot write '" + path + "': " + messages.FirstMessage());
    WriteBytes(temporary, bytes);
  });
}

} // namespace meshseg
