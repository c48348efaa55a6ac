// libFuzzer target: 3D Slicer's segmentation file reader (.seg.nrrd: the NRRD header, the segment
// fields, the layers). DataError and FileError are correct answers, anything else is a finding.
#include "FuzzInput.h"
#include "MeshSegErrors.h"
#include "MeshSegSegmentationFile.h"

#include <itkImage.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  const std::string path = meshseg::fuzz::WriteInput("input.seg.nrrd", data, size);
  try
  {
    meshseg::ReadSegmentationFile(path);
  }
  catch (const meshseg::DataError&)
  {
  }
  catch (const meshseg::FileError&)
  {
  }
  return 0;
}
