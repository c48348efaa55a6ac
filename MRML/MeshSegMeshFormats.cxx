#include "MeshSegMeshFormats.h"

#include "MeshSegErrors.h"
#include "MeshSegText.h"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

namespace meshseg::formats {

namespace {

/// Parses one number as strtod does (so "nan" and "inf" are read, and refused later as
/// non-finite coordinates with a clear message).
bool ParseNumber(const std::string& token, double& value)
{
  char* end = nullptr;
  value = std::strtod(token.c_str(), &end);
  return !token.empty() && end == token.c_str() + token.size();
}

bool ParseIndex(const std::string& token, long long& value)
{
  char* end = nullptr;
  value = std::strtoll(token.c_str(), &end, 10);
  return !token.empty() && end != token.c_str();
}

vtkSmartPointer<vtkPolyData> MakePolyData(vtkPoints* points, vtkCellArray* polys)
{
  auto polyData = vtkSmartPointer<vtkPolyData>::New();
  polyData->SetPoints(points);
  polyData->SetPolys(polys);
  return polyData;
}

void WriteOBJOrOFF(const SurfaceMesh& mesh, const std::string& path, bool obj)
{
  std::ofstream out(path);
  out.precision(17);
  if (obj)
    out << "# MeshSegmentation mesh: " << mesh.n_vertices() << " vertices, " << mesh.n_faces()
        << " triangles; millimetres, LPS\n";
  else
    out << "OFF\n" << mesh.n_vertices() << " " << mesh.n_faces() << " 0\n";
  for (const auto vh : mesh.vertices())
  {
    const auto& p = mesh.point(vh);
    out << (obj ? "v " : "") << p[0] << " " << p[1] << " " << p[2] << "\n";
  }
  for (const auto fh : mesh.faces())
  {
    out << (obj ? "f" : "3");
    for (const auto vh : mesh.fv_range(fh))
      out << " " << (obj ? vh.idx() + 1 : vh.idx());
    out << "\n";
  }
  out.flush();
  if (!out)
    throw FileError(FileError::Reason::Unwritable, "Cannot write '" + path + "'");
}

} // namespace

/// OBJ (appendix A.3): "v x y z" and "f i j k ..." with 1-based indices (negative ones count back
/// from the last vertex; "i/t/n" forms are accepted). Other statements (vn, vt, g, o, s, usemtl,
/// ...) are ignored. Coordinates are read as doubles: VTK's OBJ reader keeps only single precision.
vtkSmartPointer<vtkPolyData> ReadOBJ(const std::string& path)
{
  std::ifstream file(path);
  if (!file)
    throw FileError(FileError::Reason::Unreadable, "Cannot open '" + path + "'");
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polys;
  size_t lineNumber = 0;
  auto corrupt = [&](const std::string& what) {
    return DataError("'" + path + "' is not a valid OBJ file: line " + std::to_string(lineNumber) + ": " + what);
  };
  for (std::string line; std::getline(file, line);)
  {
    ++lineNumber;
    const std::vector<std::string> tokens = SplitWords(line.substr(0, line.find('#')));
    if (tokens.empty())
      continue;
    if (tokens[0] == "v")
    {
      double p[3];
      if (tokens.size() < 4 || !ParseNumber(tokens[1], p[0]) || !ParseNumber(tokens[2], p[1]) || !ParseNumber(tokens[3], p[2]))
        throw corrupt("a vertex needs three coordinates");
      points->InsertNextPoint(p);
    }
    else if (tokens[0] == "f")
    {
      if (tokens.size() < 4)
        throw corrupt("a face needs at least three vertices");
      std::vector<vtkIdType> ids;
      for (size_t t = 1; t < tokens.size(); ++t)
      {
        long long index = 0;
        if (!ParseIndex(tokens[t], index) || index == 0)
          throw corrupt("'" + tokens[t] + "' is not a vertex index");
        ids.push_back(static_cast<vtkIdType>(index > 0 ? index - 1 : points->GetNumberOfPoints() + index));
      }
      polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    }
  }
  if (points->GetNumberOfPoints() == 0 || polys->GetNumberOfCells() == 0)
    throw DataError("'" + path + "' contains no mesh (no 'v' and 'f' lines)");
  return MakePolyData(points, polys);
}

/// OFF: "OFF", then "nv nf ne", nv lines "x y z", nf lines "n i0 .. in-1" (anything after the
/// indices, e.g. a colour, is ignored); '#' starts a comment.
vtkSmartPointer<vtkPolyData> ReadOFF(const std::string& path)
{
  std::ifstream file(path);
  if (!file)
    throw FileError(FileError::Reason::Unreadable, "Cannot open '" + path + "'");
  std::vector<std::vector<std::string>> lines;
  for (std::string line; std::getline(file, line);)
  {
    std::vector<std::string> tokens = SplitWords(line.substr(0, line.find('#')));
    if (!tokens.empty())
      lines.push_back(std::move(tokens));
  }
  auto corrupt = [&](const std::string& what) { return DataError("'" + path + "' is not a valid OFF file: " + what); };
  if (lines.empty() || lines[0][0] != "OFF")
    throw corrupt("the header 'OFF' is missing");
  long long numberOfVertices = -1, numberOfFaces = -1;
  if (lines.size() < 2 || lines[1].size() < 2 || !ParseIndex(lines[1][0], numberOfVertices) ||
      !ParseIndex(lines[1][1], numberOfFaces) || numberOfVertices <= 0 || numberOfFaces <= 0 ||
      static_cast<long long>(lines.size()) < 2 + numberOfVertices + numberOfFaces)
    throw corrupt("the vertex and face counts do not match the file");

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (long long i = 0; i < numberOfVertices; ++i)
  {
    const auto& tokens = lines[2 + i];
    double p[3];
    if (tokens.size() < 3 || !ParseNumber(tokens[0], p[0]) || !ParseNumber(tokens[1], p[1]) || !ParseNumber(tokens[2], p[2]))
      throw corrupt("vertex " + std::to_string(i) + " does not have three coordinates");
    points->InsertNextPoint(p);
  }
  vtkNew<vtkCellArray> polys;
  for (long long f = 0; f < numberOfFaces; ++f)
  {
    const auto& tokens = lines[2 + numberOfVertices + f];
    long long n = 0;
    if (!ParseIndex(tokens[0], n) || n < 3 || static_cast<long long>(tokens.size()) < 1 + n)
      throw corrupt("face " + std::to_string(f) + " is not a polygon of at least three vertices");
    std::vector<vtkIdType> ids(static_cast<size_t>(n));
    for (long long c = 0; c < n; ++c)
    {
      long long index = 0;
      if (!ParseIndex(tokens[1 + c], index))
        throw corrupt("face " + std::to_string(f) + " has an index that is not a number");
      ids[c] = static_cast<vtkIdType>(index);
    }
    polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }
  return MakePolyData(points, polys);
}


namespace {

struct PLYProperty
{
  std::string name, type, countType; // countType set for list properties
};

struct PLYElement
{
  std::string name;
  long long count = 0;
  std::vector<PLYProperty> properties;
};

size_t PLYTypeSize(const std::string& type)
{
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "int32" || type == "uint32" || type == "float" || type == "float32") return 4;
  if (type == "double" || type == "float64") return 8;
  return 0;
}

/// Reads the values of a PLY body one at a time, in ASCII or binary of either byte order.
class PLYBodyReader
{
public:
  PLYBodyReader(std::istream& in, const std::string& format, const std::string& path)
    : In(in), Ascii(format == "ascii"), Path(path)
  {
    const uint16_t probe = 1;
    const bool hostLittle = *reinterpret_cast<const uint8_t*>(&probe) == 1;
    this->Swap = !this->Ascii && ((format == "binary_little_endian") != hostLittle);
  }

  double Read(const std::string& type)
  {
    if (this->Ascii)
    {
      std::string token;
      double value;
      if (!(this->In >> token) || !ParseNumber(token, value))
        throw DataError("'" + this->Path + "' is not a valid PLY mesh: the data end early or hold a non-number");
      return value;
    }
    unsigned char bytes[8];
    const size_t size = PLYTypeSize(type);
    if (!this->In.read(reinterpret_cast<char*>(bytes), static_cast<std::streamsize>(size)))
      throw DataError("'" + this->Path + "' is not a valid PLY mesh: the file ends early (truncated)");
    if (this->Swap)
      std::reverse(bytes, bytes + size);
    auto as = [&](auto value) {
      std::memcpy(&value, bytes, sizeof(value));
      return static_cast<double>(value);
    };
    if (type == "char" || type == "int8") return as(int8_t());
    if (type == "uchar" || type == "uint8") return as(uint8_t());
    if (type == "short" || type == "int16") return as(int16_t());
    if (type == "ushort" || type == "uint16") return as(uint16_t());
    if (type == "int" || type == "int32") return as(int32_t());
    if (type == "uint" || type == "uint32") return as(uint32_t());
    if (type == "float" || type == "float32") return as(float());
    return as(double());
  }

private:
  std::istream& In;
  bool Ascii;
  bool Swap = false;
  std::string Path;
};

} // namespace

vtkSmartPointer<vtkPolyData> ReadPLY(const std::string& path)
{
  std::ifstream file(path, std::ios::binary);
  if (!file)
    throw FileError(FileError::Reason::Unreadable, "Cannot open '" + path + "'");
  auto corrupt = [&](const std::string& what) { return DataError("'" + path + "' is not a valid PLY mesh: " + what); };
  const auto fileSize = static_cast<long long>(std::filesystem::file_size(path));

  std::string line, format;
  if (!std::getline(file, line) || line.compare(0, 3, "ply") != 0)
    throw corrupt("the header 'ply' is missing");
  std::vector<PLYElement> elements;
  bool ended = false;
  while (!ended && std::getline(file, line))
  {
    const std::vector<std::string> tokens = SplitWords(line);
    if (tokens.empty() || tokens[0] == "comment" || tokens[0] == "obj_info")
      continue;
    if (tokens[0] == "end_header")
      ended = true;
    else if (tokens[0] == "format" && tokens.size() >= 2)
      format = tokens[1];
    else if (tokens[0] == "element" && tokens.size() == 3)
    {
      PLYElement element;
      element.name = tokens[1];
      if (!ParseIndex(tokens[2], element.count) || element.count < 0 || element.count > fileSize)
        throw corrupt("element '" + element.name + "' has an impossible count");
      elements.push_back(element);
    }
    else if (tokens[0] == "property" && !elements.empty())
    {
      PLYProperty property;
      if (tokens.size() == 5 && tokens[1] == "list")
        property = { tokens[4], tokens[3], tokens[2] };
      else if (tokens.size() == 3)
        property = { tokens[2], tokens[1], "" };
      else
        throw corrupt("malformed property line '" + line + "'");
      if (!PLYTypeSize(property.type) || (!property.countType.empty() && !PLYTypeSize(property.countType)))
        throw corrupt("unknown property type in '" + line + "'");
      elements.back().properties.push_back(property);
    }
    else
      throw corrupt("unexpected header line '" + line + "'");
  }
  if (!ended)
    throw corrupt("the header has no end_header");
  if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
    throw corrupt("unknown format '" + format + "'");

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polys;
  bool hasVertices = false, hasFaces = false;
  PLYBodyReader body(file, format, path);
  std::vector<vtkIdType> ids;
  for (const PLYElement& element : elements)
  {
    // Where each value goes: a coordinate (0, 1, 2) of a vertex, the face's index list (3), or
    // nowhere (-1).
    std::vector<int> target(element.properties.size(), -1);
    for (size_t k = 0; k < element.properties.size(); ++k)
    {
      const PLYProperty& property = element.properties[k];
      if (element.name == "vertex" && property.countType.empty())
        target[k] = property.name == "x" ? 0 : property.name == "y" ? 1 : property.name == "z" ? 2 : -1;
      if (element.name == "face" && !property.countType.empty() &&
          (property.name == "vertex_indices" || property.name == "vertex_index"))
        target[k] = 3;
    }
    const auto targets = [&](int t) { return std::count(target.begin(), target.end(), t); };
    if (element.name == "vertex")
    {
      if (targets(0) != 1 || targets(1) != 1 || targets(2) != 1)
        throw corrupt("the vertex element needs x, y and z");
      hasVertices = true;
    }
    if (element.name == "face")
    {
      if (targets(3) != 1)
        throw corrupt("the face element needs one vertex_indices list");
      hasFaces = true;
    }
    for (long long e = 0; e < element.count; ++e)
    {
      double p[3] = { 0.0, 0.0, 0.0 };
      for (size_t k = 0; k < element.properties.size(); ++k)
      {
        const PLYProperty& property = element.properties[k];
        if (property.countType.empty())
        {
          const double value = body.Read(property.type);
          if (target[k] >= 0)
            p[target[k]] = value;
          continue;
        }
        const double count = body.Read(property.countType);
        if (!(count >= 0 && count <= 1e6))
          throw corrupt("a list with an impossible number of entries");
        ids.resize(static_cast<size_t>(count));
        for (auto& id : ids)
          id = static_cast<vtkIdType>(body.Read(property.type));
        if (target[k] == 3)
          polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
      }
      if (element.name == "vertex")
        points->InsertNextPoint(p);
    }
  }
  if (!hasVertices || !hasFaces)
    throw corrupt("it needs a vertex and a face element");
  return MakePolyData(points, polys);
}


void WriteOBJ(const SurfaceMesh& mesh, const std::string& path) { WriteOBJOrOFF(mesh, path, true); }

void WriteOFF(const SurfaceMesh& mesh, const std::string& path) { WriteOBJOrOFF(mesh, path, false); }

void WritePLY(const SurfaceMesh& mesh, const std::string& path)
{
  std::ofstream out(path, std::ios::binary);
  out << "ply\nformat binary_little_endian 1.0\ncomment MeshSegmentation mesh; millimetres, LPS\n"
      << "element vertex " << mesh.n_vertices() << "\nproperty double x\nproperty double y\nproperty double z\n"
      << "element face " << mesh.n_faces() << "\nproperty list uchar int vertex_indices\nend_header\n";
  const uint16_t probe = 1;
  const bool hostLittle = *reinterpret_cast<const uint8_t*>(&probe) == 1;
  auto put = [&](auto value) {
    unsigned char bytes[sizeof(value)];
    std::memcpy(bytes, &value, sizeof(value));
    if (!hostLittle)
      std::reverse(bytes, bytes + sizeof(value));
    out.write(reinterpret_cast<const char*>(bytes), sizeof(value));
  };
  for (const auto vh : mesh.vertices())
    for (int d = 0; d < 3; ++d)
      put(mesh.point(vh)[d]);
  for (const auto fh : mesh.faces())
  {
    put(static_cast<uint8_t>(3));
    for (const auto vh : mesh.fv_range(fh))
      put(static_cast<int32_t>(vh.idx()));
  }
  out.flush();
  if (!out)
    throw FileError(FileError::Reason::Unwritable, "Cannot write '" + path + "'");
}

} // namespace meshseg::formats
