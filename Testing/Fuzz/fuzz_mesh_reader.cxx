// libFuzzer target: the mesh readers (OBJ, OFF, PLY, STL, VTK, VTP). The first byte picks the
// format; a documented error (DataError, FileError) is a correct answer, anything else (another
// exception, a crash, a leak, a sanitizer report) is a finding.
#include "FuzzInput.h"
#include "MeshSegErrors.h"
#include "MeshSegMeshIO.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static const char* const extensions[] = { ".obj", ".off", ".ply", ".stl", ".vtk", ".vtp" };
  if (size == 0)
    return 0;
  const std::string path = meshseg::fuzz::WriteInput(std::string("input") + extensions[data[0] % 6], data + 1, size - 1);
  try
  {
    meshseg::MeshCheckReport report;
    meshseg::ReadSurfaceMesh(path, &report);
  }
  catch (const meshseg::DataError&)
  {
  }
  catch (const meshseg::FileError&)
  {
  }
  return 0;
}
