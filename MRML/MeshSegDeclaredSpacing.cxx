#include "MeshSegDeclaredSpacing.h"

#include "MeshSegErrors.h"
#include "MeshSegFileUtilities.h"
#include "MeshSegText.h"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <vector>

namespace meshseg {

namespace {

[[noreturn]] void Unknown(const std::string& path, size_t axis, const std::string& said)
{
  throw DataError("'" + path + "': the spacing of axis " + std::to_string(axis) + " is not given (" + said +
                  "), and a segmentation needs real voxel sizes; set them in the file");
}

/// NRRD (teem's format description): "spacings:" gives one value per axis, "nan" when unknown;
/// "kinds:" says which axes are spatial ("domain", "space"; absent means every axis is).
void CheckNrrd(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::string line, spacings, kinds;
  bool haveSpacings = false, haveKinds = false;
  size_t read = 0;
  while (std::getline(in, line) && read < (size_t(1) << 20))
  {
    read += line.size() + 1;
    if (!line.empty() && line.back() == '\r')
      line.pop_back();
    if (line.empty())
      break; // the end of the header
    const auto colon = line.find(": ");
    if (line[0] == '#' || colon == std::string::npos)
      continue;
    const std::string key = LowerCase(line.substr(0, colon));
    if (key == "spacings")
      spacings = line.substr(colon + 2), haveSpacings = true;
    else if (key == "kinds")
      kinds = line.substr(colon + 2), haveKinds = true;
  }
  if (!haveSpacings)
    return; // "space directions" (checked by ITK and ValidateImage) or no spacing: 1 mm by the format
  const std::vector<std::string> values = SplitWords(spacings), axisKinds = SplitWords(LowerCase(kinds));
  size_t spatial = 0;
  for (size_t axis = 0; axis < values.size() && spatial < 3; ++axis)
  {
    const std::string kind = haveKinds && axis < axisKinds.size() ? axisKinds[axis] : "domain";
    if (kind != "domain" && kind != "space")
      continue;
    ++spatial;
    if (LowerCase(values[axis]) == "nan")
      Unknown(path, axis, "\"nan\" in the header's spacings");
  }
}

/// NIfTI-1 / Analyze 7.5 (348-byte header, either byte order): dim[0] at byte 40 is the number of
/// axes, pixdim[1..3] at byte 80 the spatial voxel sizes. (ITK 5.2 reads no NIfTI-2.)
void CheckNifti(const std::string& path)
{
  gzFile file = gzopen(path.c_str(), "rb"); // reads plain files as they are
  if (!file)
    return;
  std::array<unsigned char, 348> header{};
  const int got = gzread(file, header.data(), static_cast<unsigned>(header.size()));
  gzclose(file);
  if (got != static_cast<int>(header.size()))
    return;
  auto read = [&](size_t offset, auto value, bool swapped) {
    std::memcpy(&value, header.data() + offset, sizeof(value));
    if (swapped)
      std::reverse(reinterpret_cast<unsigned char*>(&value), reinterpret_cast<unsigned char*>(&value) + sizeof(value));
    return value;
  };
  const bool swapped = read(0, int32_t(), false) != 348;
  if (swapped && read(0, int32_t(), true) != 348)
    return;
  const int dimensions = read(40, int16_t(), swapped);
  for (int i = 1; i <= std::min(dimensions, 3); ++i)
  {
    const float pixdim = read(76 + 4 * static_cast<size_t>(i), float(), swapped);
    if (!std::isfinite(pixdim) || pixdim == 0.0f)
      Unknown(path, static_cast<size_t>(i - 1), "pixdim[" + std::to_string(i) + "] is " +
                                                     (std::isnan(pixdim) ? "NaN" : pixdim == 0.0f ? "0" : "infinite"));
  }
}

} // namespace

void RequireDeclaredSpacing(const std::string& path)
{
  const std::string extension = FileExtension(path);
  if (extension == ".nrrd" || extension == ".nhdr")
    CheckNrrd(path);
  else if (extension == ".nii" || extension == ".nii.gz" || extension == ".hdr")
    CheckNifti(path);
}

} // namespace meshseg
