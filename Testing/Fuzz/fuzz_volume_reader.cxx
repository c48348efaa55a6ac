// libFuzzer target: the volume reader (NRRD, NIfTI, MetaImage headers and data). The first byte
// picks the format; DataError and FileError are correct answers, anything else is a finding.
#include "FuzzInput.h"
#include "MeshSegErrors.h"
#include "MeshSegVolumeIO.h"

#include <itkImage.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static const char* const extensions[] = { ".nrrd", ".nii", ".mha", ".nii.gz" };
  if (size == 0)
    return 0;
  const std::string path = meshseg::fuzz::WriteInput(std::string("input") + extensions[data[0] % 4], data + 1, size - 1);
  try
  {
    meshseg::ReadVolumeSeries(path);
  }
  catch (const meshseg::DataError&)
  {
  }
  catch (const meshseg::FileError&)
  {
  }
  return 0;
}
