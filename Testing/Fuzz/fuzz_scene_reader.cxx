// libFuzzer target: the scene file reader, in a folder that also holds a valid mesh file the
// scene may name. DataError and FileError are correct answers; the scene must stay empty then.
#include "FuzzInput.h"
#include "MeshSegErrors.h"
#include "vtkMeshSegScene.h"

#include <vtkNew.h>

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static const bool meshWritten = [] {
    const char tetra[] = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
    meshseg::fuzz::WriteInput("good_mesh.obj", reinterpret_cast<const uint8_t*>(tetra), sizeof(tetra) - 1);
    return true;
  }();
  (void)meshWritten;
  const std::string path = meshseg::fuzz::WriteInput("scene.mrml", data, size);
  vtkNew<vtkMeshSegScene> scene;
  try
  {
    scene->Import(path);
  }
  catch (const meshseg::DataError&)
  {
    if (!scene->GetNodes().empty())
      std::abort(); // a failed import must leave the scene as it was
  }
  catch (const meshseg::FileError&)
  {
    if (!scene->GetNodes().empty())
      std::abort();
  }
  return 0;
}
