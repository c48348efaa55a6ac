// Volume files through ITK: 3D and 4D round trips in every format, DICOM series, bad files.
#include "MeshSegErrors.h"
#include "MeshSegTestUtilities.h"
#include "MeshSegVolumeIO.h"

#include <gtest/gtest.h>
#include <itkGDCMImageIO.h>
#include <itkImage.h>
#include <itkImageSeriesWriter.h>
#include <itkMetaDataObject.h>
#include <itkNumericSeriesFileNames.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>

using namespace meshseg;
using meshseg::testing::ScratchFolder;
using meshseg::testing::WriteText;

namespace {

/// An anisotropic, rotated 7 x 6 x 5 image with integer voxel values (exact in every type).
FloatImage3::Pointer MakeTestImage(float offset = 0.0f)
{
  auto image = FloatImage3::New();
  FloatImage3::RegionType region;
  region.SetSize({ { 7, 6, 5 } });
  image->SetRegions(region);
  const double spacing[3] = { 0.9, 0.8, 2.5 };
  const double origin[3] = { -12.5, 30.25, 7.0 };
  image->SetSpacing(spacing);
  image->SetOrigin(origin);
  FloatImage3::DirectionType direction; // 30 degrees about z
  direction.SetIdentity();
  direction(0, 0) = std::cos(M_PI / 6);
  direction(0, 1) = -std::sin(M_PI / 6);
  direction(1, 0) = std::sin(M_PI / 6);
  direction(1, 1) = std::cos(M_PI / 6);
  image->SetDirection(direction);
  image->Allocate();
  float* voxels = image->GetBufferPointer();
  for (size_t v = 0; v < region.GetNumberOfPixels(); ++v)
    voxels[v] = static_cast<float>((v * 37) % 251) - 100.0f + offset;
  return image;
}

void ExpectSameImage(const FloatImage3* expected, const FloatImage3* actual, double geometryTolerance)
{
  ASSERT_EQ(expected->GetLargestPossibleRegion().GetSize(), actual->GetLargestPossibleRegion().GetSize());
  for (unsigned d = 0; d < 3; ++d)
  {
    EXPECT_NEAR(expected->GetSpacing()[d], actual->GetSpacing()[d], geometryTolerance);
    EXPECT_NEAR(expected->GetOrigin()[d], actual->GetOrigin()[d], geometryTolerance);
    for (unsigned c = 0; c < 3; ++c)
      EXPECT_NEAR(expected->GetDirection()(d, c), actual->GetDirection()(d, c), geometryTolerance);
  }
  const size_t n = expected->GetLargestPossibleRegion().GetNumberOfPixels();
  for (size_t v = 0; v < n; ++v)
    ASSERT_EQ(expected->GetBufferPointer()[v], actual->GetBufferPointer()[v]) << "voxel " << v;
}

} // namespace

class VolumeFormatRoundTrip : public ::testing::TestWithParam<std::string>
{
};

TEST_P(VolumeFormatRoundTrip, ShortVolumeRoundTripsExactly)
{
  ScratchFolder folder("VolumeRoundTrip" + std::to_string(std::hash<std::string>()(GetParam())));
  const auto image = MakeTestImage();
  const std::string path = folder.File("volume" + GetParam());
  WriteVolume(image, "short", path);
  EXPECT_EQ(folder.NumberOfEntries(), 1u);
  const LoadedVolume loaded = ReadVolume(path);
  EXPECT_EQ(loaded.componentType, "short");
  // NIfTI stores its geometry in single precision.
  ExpectSameImage(image, loaded.image, 1e-5);
}

TEST_P(VolumeFormatRoundTrip, FourDimensionalSeriesRoundTrips)
{
  ScratchFolder folder("VolumeSeriesRoundTrip" + std::to_string(std::hash<std::string>()(GetParam())));
  const auto a = MakeTestImage(0.0f), b = MakeTestImage(5.0f), c = MakeTestImage(-7.0f);
  const std::string path = folder.File("series" + GetParam());
  WriteVolumeSeries({ a, b, c }, "short", path);
  const std::vector<LoadedVolume> loaded = ReadVolumeSeries(path);
  ASSERT_EQ(loaded.size(), 3u);
  ExpectSameImage(a, loaded[0].image, 1e-5);
  ExpectSameImage(b, loaded[1].image, 1e-5);
  ExpectSameImage(c, loaded[2].image, 1e-5);
  EXPECT_THROW(ReadVolume(path), DataError) << "a 4D file is not one volume";
}

INSTANTIATE_TEST_SUITE_P(AllFormats, VolumeFormatRoundTrip, ::testing::Values(".nrrd", ".nii", ".nii.gz", ".mha"),
                         [](const auto& info) {
                           std::string name = info.param.substr(1);
                           std::replace(name.begin(), name.end(), '.', '_');
                           return name;
                         });

TEST(MeshSegVolumeIO, PixelTypesAreConvertedWithRoundingAndClamping)
{
  ScratchFolder folder("VolumePixelTypes");
  auto image = MakeTestImage();
  image->GetBufferPointer()[0] = 300.4f;  // clamps to 255 as unsigned char
  image->GetBufferPointer()[1] = -3.6f;   // clamps to 0
  image->GetBufferPointer()[2] = 41.5f;   // rounds to 42
  WriteVolume(image, "unsigned_char", folder.File("uchar.nrrd"));
  const LoadedVolume loaded = ReadVolume(folder.File("uchar.nrrd"));
  EXPECT_EQ(loaded.componentType, "unsigned_char");
  EXPECT_EQ(loaded.image->GetBufferPointer()[0], 255.0f);
  EXPECT_EQ(loaded.image->GetBufferPointer()[1], 0.0f);
  EXPECT_EQ(loaded.image->GetBufferPointer()[2], 42.0f);
  image->GetBufferPointer()[3] = 0.125f;
  WriteVolume(image, "float", folder.File("float.nrrd"));
  EXPECT_EQ(ReadVolume(folder.File("float.nrrd")).image->GetBufferPointer()[3], 0.125f);
  EXPECT_THROW(WriteVolume(image, "complex", folder.File("bad.nrrd")), std::invalid_argument);
  EXPECT_THROW(WriteVolume(image, "short", folder.File("detached.mhd")), FileError);
}

TEST(MeshSegVolumeIO, DicomSeriesFolderIsRead)
{
  // Five MR slices 2.5 mm apart, written with GDCM: one file per slice with its position.
  ScratchFolder folder("VolumeDicom");
  using ShortImage = itk::Image<int16_t, 3>;
  using SliceImage = itk::Image<int16_t, 2>;
  const auto reference = MakeTestImage();
  auto image = ShortImage::New();
  image->SetRegions(reference->GetLargestPossibleRegion());
  const double spacing[3] = { 0.9, 0.8, 2.5 };
  const double origin[3] = { -12.5, 30.25, 7.0 };
  image->SetSpacing(spacing);
  image->SetOrigin(origin);
  image->Allocate();
  const size_t n = reference->GetLargestPossibleRegion().GetNumberOfPixels();
  std::copy(reference->GetBufferPointer(), reference->GetBufferPointer() + n, image->GetBufferPointer());

  std::vector<itk::MetaDataDictionary> slices(5);
  std::vector<itk::MetaDataDictionary*> dictionaries;
  for (int k = 0; k < 5; ++k)
  {
    auto& d = slices[k];
    itk::EncapsulateMetaData<std::string>(d, "0008|0060", "MR");
    itk::EncapsulateMetaData<std::string>(d, "0008|0016", "1.2.840.10008.5.1.4.1.1.4"); // MR Image Storage
    itk::EncapsulateMetaData<std::string>(d, "0020|000d", "1.2.826.0.1.3680043.2.1125.77.1");
    itk::EncapsulateMetaData<std::string>(d, "0020|000e", "1.2.826.0.1.3680043.2.1125.77.2");
    itk::EncapsulateMetaData<std::string>(d, "0020|0013", std::to_string(k + 1));
    itk::EncapsulateMetaData<std::string>(d, "0020|0037", "1\\0\\0\\0\\1\\0");
    itk::EncapsulateMetaData<std::string>(d, "0020|0032", "-12.5\\30.25\\" + std::to_string(7.0 + 2.5 * k));
    itk::EncapsulateMetaData<std::string>(d, "0018|0050", "2.5");
    dictionaries.push_back(&d);
  }
  auto names = itk::NumericSeriesFileNames::New();
  names->SetStartIndex(1);
  names->SetEndIndex(5);
  names->SetSeriesFormat(folder.File("slice%03d.dcm"));
  auto io = itk::GDCMImageIO::New();
  io->KeepOriginalUIDOn();
  auto writer = itk::ImageSeriesWriter<ShortImage, SliceImage>::New();
  writer->SetInput(image);
  writer->SetImageIO(io);
  writer->SetFileNames(names->GetFileNames());
  writer->SetMetaDataDictionaryArray(&dictionaries);
  writer->Update();

  const LoadedVolume loaded = ReadVolume(folder.Path.string());
  const auto size = loaded.image->GetLargestPossibleRegion().GetSize();
  EXPECT_EQ(size[0], 7u);
  EXPECT_EQ(size[1], 6u);
  EXPECT_EQ(size[2], 5u);
  EXPECT_EQ(loaded.componentType, "short");
  for (size_t v = 0; v < n; ++v)
    ASSERT_EQ(loaded.image->GetBufferPointer()[v], reference->GetBufferPointer()[v]) << "voxel " << v;
  for (unsigned d = 0; d < 3; ++d)
  {
    EXPECT_NEAR(loaded.image->GetSpacing()[d], spacing[d], 1e-4);
    EXPECT_NEAR(loaded.image->GetOrigin()[d], origin[d], 1e-4);
  }
}

TEST(MeshSegVolumeIO, EmptyDicomFolderIsADataError)
{
  ScratchFolder folder("VolumeDicomEmpty");
  EXPECT_THROW(ReadVolume(folder.Path.string()), DataError);
}

TEST(MeshSegVolumeIO, MissingFileIsFileNotFound)
{
  try
  {
    ReadVolume("/nonexistent/volume.nrrd");
    FAIL();
  }
  catch (const FileError& error)
  {
    EXPECT_EQ(error.GetReason(), FileError::Reason::NotFound);
  }
}

TEST(MeshSegVolumeIO, TruncatedAndGarbageFilesAreDataErrors)
{
  ScratchFolder folder("VolumeTruncated");
  // An uncompressed NRRD cut in the middle of its voxels.
  const std::string full = folder.File("full.nrrd");
  {
    auto writer = itk::ImageFileWriter<FloatImage3>::New();
    writer->SetInput(MakeTestImage());
    writer->SetFileName(full);
    writer->SetUseCompression(false);
    writer->Update();
  }
  const std::string bytes = meshseg::testing::ReadBytes(full);
  WriteText(folder.File("truncated.nrrd"), bytes.substr(0, bytes.size() - 400));
  WriteText(folder.File("garbage.nrrd"), "NRRD0004\ntype: banana\n\n\x01\x02");
  WriteText(folder.File("garbage.nii"), std::string(100, 'x'));
  for (const char* name : { "truncated.nrrd", "garbage.nrrd", "garbage.nii" })
  {
    try
    {
      ReadVolume(folder.File(name));
      ADD_FAILURE() << name << ": no exception";
    }
    catch (const DataError& error)
    {
      EXPECT_NE(std::string(error.what()).find(name), std::string::npos) << error.what();
    }
  }
}

TEST(MeshSegVolumeIO, EmptyOrInvalidGeometryIsRefused)
{
  auto empty = FloatImage3::New();
  FloatImage3::RegionType region;
  region.SetSize({ { 4, 0, 3 } });
  empty->SetRegions(region);
  empty->Allocate();
  EXPECT_THROW(ValidateImage(empty, "empty"), DataError);
  auto sheared = MakeTestImage();
  auto direction = sheared->GetDirection();
  direction(0, 1) = 0.5;
  sheared->SetDirection(direction);
  EXPECT_THROW(ValidateImage(sheared, "sheared"), DataError);
  EXPECT_THROW(ValidateImage(nullptr, "null"), DataError);
  EXPECT_NO_THROW(ValidateImage(MakeTestImage(), "good"));
}

namespace {

template <typename T> void Put(std::string& bytes, size_t offset, T value, bool bigEndian)
{
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  if (bigEndian)
    std::reverse(raw, raw + sizeof(T));
  bytes.replace(offset, sizeof(T), raw, sizeof(T));
}

/// A 2 x 2 x 2 float NIfTI-1 file with pixdim[1..3] = spacing.
std::string Nifti(const double spacing[3], bool bigEndian)
{
  std::string bytes(352 + 8 * sizeof(float), '\0');
  Put<int32_t>(bytes, 0, 348, bigEndian);
  for (size_t i = 0; i < 8; ++i) // dim, pixdim
  {
    Put<int16_t>(bytes, 40 + 2 * i, static_cast<int16_t>(i == 0 ? 3 : i <= 3 ? 2 : 1), bigEndian);
    Put<float>(bytes, 76 + 4 * i, static_cast<float>(i >= 1 && i <= 3 ? spacing[i - 1] : 1.0), bigEndian);
  }
  Put<int16_t>(bytes, 70, 16, bigEndian); // datatype float32
  Put<int16_t>(bytes, 72, 32, bigEndian); // bitpix
  Put<float>(bytes, 108, 352.0f, bigEndian); // vox_offset
  bytes.replace(344, 4, "n+1\0", 4);
  for (size_t v = 0; v < 8; ++v)
    Put<float>(bytes, 352 + 4 * v, 1.0f, bigEndian);
  return bytes;
}

std::string SpacingError(const std::string& path)
{
  try
  {
    ReadVolumeSeries(path);
  }
  catch (const DataError& error)
  {
    return error.what();
  }
  return "";
}

} // namespace

// ITK reads NRRD's "nan" spacing and NIfTI's zero pixdim as 1 mm; the header is checked first.
TEST(MeshSegVolumeIO, UnknownSpacingOfASpatialAxisIsRefused)
{
  ScratchFolder folder("VolumeUnknownSpacing");
  const std::string voxels(16 * sizeof(float), '\0');
  auto nrrd = [&](const std::string& name, const std::string& fields) {
    WriteText(folder.File(name), "NRRD0004\ntype: float\ndimension: 4\nsizes: 2 2 2 2\n" + fields +
                                   "encoding: raw\nendian: little\n\n" + voxels);
    return folder.File(name);
  };
  // A list axis has no spacing: "nan" there is what the format says, and the volumes are read.
  const auto list = ReadVolumeSeries(nrrd("list.nrrd", "kinds: list domain domain domain\nspacings: nan 0.5 2 3\n"));
  ASSERT_EQ(list.size(), 2u);
  EXPECT_DOUBLE_EQ(list[0].image->GetSpacing()[0], 0.5);
  EXPECT_DOUBLE_EQ(list[0].image->GetSpacing()[2], 3.0);
  EXPECT_NE(SpacingError(nrrd("list_nan.nrrd", "kinds: list domain domain domain\nspacings: nan 0.5 nan 3\n"))
              .find("spacing of axis 2 is not given"), std::string::npos);
  EXPECT_NE(SpacingError(nrrd("time_nan.nrrd", "spacings: 1 nan 1 1\n")).find("spacing of axis 1 is not given"),
            std::string::npos);

  const double good[3] = { 0.5, 2.0, 3.0 }, zero[3] = { 0.5, 0.0, 3.0 }, nan[3] = { 0.5, 2.0, std::nan("") };
  for (bool bigEndian : { false, true })
  {
    const std::string tag = bigEndian ? "big-endian" : "little-endian";
    WriteText(folder.File("good-" + tag + ".nii"), Nifti(good, bigEndian));
    WriteText(folder.File("zero-" + tag + ".nii"), Nifti(zero, bigEndian));
    WriteText(folder.File("nan-" + tag + ".nii"), Nifti(nan, bigEndian));
    const LoadedVolume read = ReadVolume(folder.File("good-" + tag + ".nii"));
    EXPECT_NEAR(read.image->GetSpacing()[1], 2.0, 1e-6) << tag;
    EXPECT_NE(SpacingError(folder.File("zero-" + tag + ".nii")).find("pixdim[2] is 0"), std::string::npos) << tag;
    EXPECT_NE(SpacingError(folder.File("nan-" + tag + ".nii")).find("pixdim[3] is NaN"), std::string::npos) << tag;
  }
}
