#include "MeshSegVolumeIO.h"

#include "MeshSegDeclaredSpacing.h"
#include "MeshSegErrors.h"
#include "MeshSegFileUtilities.h"

#include <itkExtractImageFilter.h>
#include <itkGDCMImageIO.h>
#include <itkGDCMSeriesFileNames.h>
#include <itkImage.h>
#include <itkImageFileReader.h>
#include <itkImageFileWriter.h>
#include <itkImageIOFactory.h>
#include <itkImageSeriesReader.h>
#include <itkMetaDataObject.h>
#include <itkVectorImage.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>

#include <unistd.h>

namespace fs = std::filesystem;

namespace meshseg {

namespace {

template <typename T> struct TypeTag
{
  using type = T;
};

/// Calls f(TypeTag<T>) for the C++ type of an ITK component type name; false when unknown.
template <typename F> bool DispatchComponentType(const std::string& name, F&& f)
{
  if (name == "unsigned_char") f(TypeTag<uint8_t>{});
  else if (name == "char") f(TypeTag<int8_t>{});
  else if (name == "unsigned_short") f(TypeTag<uint16_t>{});
  else if (name == "short") f(TypeTag<int16_t>{});
  else if (name == "unsigned_int") f(TypeTag<uint32_t>{});
  else if (name == "int") f(TypeTag<int32_t>{});
  else if (name == "float") f(TypeTag<float>{});
  else if (name == "double") f(TypeTag<double>{});
  else return false;
  return true;
}

template <typename T> T ConvertVoxel(float value)
{
  if constexpr (std::is_floating_point_v<T>)
    return static_cast<T>(value);
  else
  {
    if (std::isnan(value))
      return T(0);
    const double rounded = std::round(static_cast<double>(value));
    return static_cast<T>(std::clamp(rounded, static_cast<double>(std::numeric_limits<T>::lowest()),
                                     static_cast<double>(std::numeric_limits<T>::max())));
  }
}

/// ITK's description without its "itk::ERROR: NrrdImageIO(0x...): " prefix; of NrrdIO's chain of
/// "[nrrd] function: trouble ..." lines only the last, which says what is wrong.
std::string ItkMessage(const itk::ExceptionObject& error)
{
  std::string message = error.GetDescription();
  const auto object = message.find("): ");
  if ((message.rfind("itk::", 0) == 0 || message.rfind("ITK ERROR", 0) == 0) && object != std::string::npos)
    message = message.substr(object + 3);
  const auto nrrd = message.rfind("[nrrd] ");
  if (nrrd != std::string::npos)
    message = message.substr(nrrd + 7);
  std::replace(message.begin(), message.end(), '\n', ' ');
  while (!message.empty() && message.back() == ' ')
    message.pop_back();
  return message;
}

/// MetaIO reports what it cannot parse on std::cerr itself, not through ITK: while an object of
/// this class lives, the process' standard error goes to a scratch file, whose text Text()
/// returns (so that it can become part of the error instead of lines on the terminal).
class StandardErrorCapture
{
public:
  StandardErrorCapture() : Scratch(std::tmpfile()), Saved(-1)
  {
    std::fflush(stderr);
    if (this->Scratch)
    {
      this->Saved = ::dup(STDERR_FILENO);
      ::dup2(::fileno(this->Scratch), STDERR_FILENO);
    }
  }
  ~StandardErrorCapture()
  {
    this->Restore();
    if (this->Scratch)
      std::fclose(this->Scratch);
  }
  StandardErrorCapture(const StandardErrorCapture&) = delete;
  StandardErrorCapture& operator=(const StandardErrorCapture&) = delete;

  /// What was written, as one line (empty when nothing was).
  std::string Text()
  {
    this->Restore();
    std::string text;
    if (!this->Scratch)
      return text;
    std::rewind(this->Scratch);
    char buffer[4096];
    size_t n = 0;
    while ((n = std::fread(buffer, 1, sizeof(buffer), this->Scratch)) > 0 && text.size() < 64 * 1024)
      text.append(buffer, n);
    std::replace(text.begin(), text.end(), '\n', ' ');
    while (!text.empty() && text.back() == ' ')
      text.pop_back();
    return text;
  }

private:
  void Restore()
  {
    if (this->Saved >= 0)
    {
      std::cerr.flush();
      ::dup2(this->Saved, STDERR_FILENO);
      ::close(this->Saved);
      this->Saved = -1;
    }
  }
  std::FILE* Scratch;
  int Saved;
};

itk::ImageIOBase::Pointer ReadHeader(const std::string& path)
{
  RequireExistingPath(path);
  itk::ImageIOBase::Pointer io = itk::ImageIOFactory::CreateImageIO(path.c_str(), itk::IOFileModeEnum::ReadMode);
  if (!io)
    throw DataError("'" + path + "' is not a volume file this program can read (NRRD, NIfTI, MetaImage, DICOM)");
  io->SetFileName(path);
  StandardErrorCapture printed;
  try
  {
    io->ReadImageInformation();
  }
  catch (const itk::ExceptionObject& error)
  {
    const std::string said = printed.Text();
    throw DataError("'" + path + "' could not be read: " + (said.empty() ? ItkMessage(error) : said));
  }
  RequireDeclaredSpacing(path);
  return io;
}

std::string SupportedComponentType(const itk::ImageIOBase* io)
{
  const std::string name = itk::ImageIOBase::GetComponentTypeAsString(io->GetComponentType());
  return IsWritableComponentType(name) ? name : "float";
}

LoadedVolume Finish(FloatImage3::Pointer image, const std::string& componentType, const std::string& path)
{
  ValidateImage(image, "'" + path + "'");
  return { image, componentType };
}

LoadedVolume ReadDicomSeries(const std::string& folder)
{
  auto names = itk::GDCMSeriesFileNames::New();
  names->SetUseSeriesDetails(true);
  names->SetDirectory(folder);
  const auto& seriesUIDs = names->GetSeriesUIDs();
  if (seriesUIDs.empty())
    throw DataError("'" + folder + "' contains no DICOM series");
  const auto fileNames = names->GetFileNames(seriesUIDs.front());
  auto dicomIO = itk::GDCMImageIO::New();
  auto reader = itk::ImageSeriesReader<FloatImage3>::New();
  reader->SetImageIO(dicomIO);
  reader->SetFileNames(fileNames);
  try
  {
    reader->Update();
  }
  catch (const itk::ExceptionObject& error)
  {
    throw DataError("DICOM series in '" + folder + "' could not be read: " + ItkMessage(error));
  }
  const std::string componentType = itk::ImageIOBase::GetComponentTypeAsString(dicomIO->GetInternalComponentType());
  return Finish(reader->GetOutput(), IsWritableComponentType(componentType) ? componentType : "float", folder);
}

void CheckExtension(const std::string& path)
{
  const std::string extension = FileExtension(path);
  for (const char* allowed : { ".nrrd", ".nii", ".nii.gz", ".mha" })
    if (extension == allowed)
      return;
  throw FileError(FileError::Reason::Unwritable,
                  "'" + path + "': volumes are written as .nrrd, .nii, .nii.gz or .mha");
}

template <typename TImage> void WriteImageFile(TImage* image, const std::string& path)
{
  WriteAtomically(path, [&](const std::string& temporary) {
    auto writer = itk::ImageFileWriter<TImage>::New();
    writer->SetInput(image);
    writer->SetFileName(temporary);
    writer->SetUseCompression(true);
    try
    {
      writer->Update();
    }
    catch (const itk::ExceptionObject& error)
    {
      throw FileError(FileError::Reason::Unwritable, "Cannot write '" + path + "': " + ItkMessage(error));
    }
  });
}

} // namespace

bool IsWritableComponentType(const std::string& componentType)
{
  return DispatchComponentType(componentType, [](auto) {});
}

std::string LabelComponentType(const std::vector<double>& values)
{
  double lowest = 0.0, highest = 0.0;
  for (double v : values)
  {
    if (v != std::round(v) || std::abs(v) > 16777216.0) // beyond 2^24 a float label is not exact either
      return "float";
    lowest = std::min(lowest, v);
    highest = std::max(highest, v);
  }
  if (lowest >= 0.0 && highest <= 255.0)
    return "unsigned_char";
  if (lowest >= -32768.0 && highest <= 32767.0)
    return "short";
  if (lowest >= 0.0 && highest <= 65535.0)
    return "unsigned_short";
  return "int";
}

void ValidateImage(const FloatImage3* image, const std::string& what)
{
  if (!image)
    throw DataError(what + ": no image");
  const auto size = image->GetLargestPossibleRegion().GetSize();
  if (size[0] == 0 || size[1] == 0 || size[2] == 0)
    throw DataError(what + ": the volume is empty (" + std::to_string(size[0]) + " x " + std::to_string(size[1]) +
                    " x " + std::to_string(size[2]) + " voxels)");
  if (image->GetBufferedRegion() != image->GetLargestPossibleRegion() || !image->GetBufferPointer())
    throw DataError(what + ": the volume's voxels are not in memory");
  for (unsigned d = 0; d < 3; ++d)
    if (!std::isfinite(image->GetSpacing()[d]) || image->GetSpacing()[d] <= 0.0 ||
        !std::isfinite(image->GetOrigin()[d]))
      throw DataError(what + ": the spacing must be positive and finite and the origin finite");
  const auto& direction = image->GetDirection();
  for (unsigned a = 0; a < 3; ++a)
    for (unsigned b = 0; b < 3; ++b)
    {
      double dot = 0.0;
      for (unsigned r = 0; r < 3; ++r)
        dot += direction(r, a) * direction(r, b);
      if (!std::isfinite(dot) || std::abs(dot - (a == b ? 1.0 : 0.0)) > 1e-4)
        throw DataError(what + ": the direction matrix is not a rotation");
    }
  const float* voxels = image->GetBufferPointer();
  const size_t count = image->GetLargestPossibleRegion().GetNumberOfPixels();
  const float* bad = std::find_if(voxels, voxels + count, [](float v) { return !std::isfinite(v); });
  if (bad != voxels + count)
  {
    const size_t first = static_cast<size_t>(bad - voxels);
    const size_t n = static_cast<size_t>(std::count_if(bad, voxels + count, [](float v) { return !std::isfinite(v); }));
    throw DataError(what + ": " + std::to_string(n) + " voxel" + (n == 1 ? " is" : "s are") +
                    " not a finite number (NaN or infinite), the first at index (" + std::to_string(first % size[0]) +
                    ", " + std::to_string(first / size[0] % size[1]) + ", " + std::to_string(first / size[0] / size[1]) +
                    ")");
  }
}

LoadedVolume ReadVolume(const std::string& path)
{
  RequireExistingPath(path);
  if (fs::is_directory(path))
    return ReadDicomSeries(path);
  std::vector<LoadedVolume> series = ReadVolumeSeries(path);
  if (series.size() != 1)
    throw DataError("'" + path + "' holds " + std::to_string(series.size()) +
                    " volumes; load it as a volume sequence");
  return series.front();
}

size_t CountVolumesInFile(const std::string& path)
{
  RequireExistingPath(path);
  if (fs::is_directory(path))
    return 1;
  itk::ImageIOBase::Pointer io = ReadHeader(path);
  if (io->GetNumberOfDimensions() > 4)
    throw DataError("'" + path + "' has " + std::to_string(io->GetNumberOfDimensions()) + " dimensions; 3 or 4 are supported");
  const size_t fourth = io->GetNumberOfDimensions() == 4 ? io->GetDimensions(3) : 1;
  return io->GetNumberOfComponents() > 1 ? io->GetNumberOfComponents() : fourth;
}

std::map<std::string, std::string> ReadVolumeFields(const std::string& path)
{
  itk::ImageIOBase::Pointer io = ReadHeader(path);
  const itk::MetaDataDictionary& dictionary = io->GetMetaDataDictionary();
  std::map<std::string, std::string> fields;
  for (const std::string& key : dictionary.GetKeys())
  {
    std::string value;
    if (itk::ExposeMetaData<std::string>(dictionary, key, value))
      fields[key] = value;
  }
  return fields;
}

std::vector<LoadedVolume> ReadVolumeSeries(const std::string& path)
{
  itk::ImageIOBase::Pointer io = ReadHeader(path);
  const std::string componentType = SupportedComponentType(io);
  const unsigned dimensions = io->GetNumberOfDimensions();
  const unsigned components = io->GetNumberOfComponents();
  if (dimensions > 4 || dimensions < 3)
    throw DataError("'" + path + "' has " + std::to_string(dimensions) + " dimensions; 3 or 4 are supported");
  const size_t fourthSize = dimensions == 4 ? io->GetDimensions(3) : 1;
  if (components > 1 && fourthSize > 1)
    throw DataError("'" + path + "' has both a fourth axis and several components per voxel");
  double voxels = static_cast<double>(components);
  for (unsigned d = 0; d < dimensions; ++d)
    voxels *= static_cast<double>(io->GetDimensions(d));
  // Float voxels, and for several components the interleaved copy as well.
  RequireAllocation(voxels * sizeof(float) * (components > 1 ? 2.0 : 1.0), "'" + path + "'");

  std::vector<LoadedVolume> volumes;
  try
  {
    if (components > 1)
    {
      // A "list" axis (e.g. NRRD kinds "list domain domain domain"): one volume per component.
      using VectorImage = itk::VectorImage<float, 3>;
      auto reader = itk::ImageFileReader<VectorImage>::New();
      reader->SetFileName(path);
      reader->Update();
      VectorImage* vectors = reader->GetOutput();
      const size_t voxels = vectors->GetLargestPossibleRegion().GetNumberOfPixels();
      for (unsigned c = 0; c < components; ++c)
      {
        auto image = FloatImage3::New();
        image->CopyInformation(vectors);
        image->SetRegions(vectors->GetLargestPossibleRegion());
        image->Allocate();
        const float* in = vectors->GetBufferPointer();
        float* out = image->GetBufferPointer();
        for (size_t v = 0; v < voxels; ++v)
          out[v] = in[v * components + c];
        volumes.push_back(Finish(image, componentType, path));
      }
    }
    else if (dimensions == 4)
    {
      using Image4 = itk::Image<float, 4>;
      auto reader = itk::ImageFileReader<Image4>::New();
      reader->SetFileName(path);
      reader->Update();
      Image4* image4 = reader->GetOutput();
      for (size_t t = 0; t < fourthSize; ++t)
      {
        auto extract = itk::ExtractImageFilter<Image4, FloatImage3>::New();
        auto region = image4->GetLargestPossibleRegion();
        region.SetSize(3, 0);
        region.SetIndex(3, static_cast<itk::IndexValueType>(t));
        extract->SetExtractionRegion(region);
        extract->SetInput(image4);
        extract->SetDirectionCollapseToSubmatrix();
        extract->Update();
        FloatImage3::Pointer image = extract->GetOutput();
        image->DisconnectPipeline();
        volumes.push_back(Finish(image, componentType, path));
      }
    }
    else
    {
      auto reader = itk::ImageFileReader<FloatImage3>::New();
      reader->SetFileName(path);
      reader->Update();
      FloatImage3::Pointer image = reader->GetOutput();
      image->DisconnectPipeline();
      volumes.push_back(Finish(image, componentType, path));
    }
  }
  catch (const itk::ExceptionObject& error)
  {
    throw DataError("'" + path + "' could not be read: " + ItkMessage(error));
  }
  catch (const std::bad_alloc&)
  {
    throw DataError("'" + path + "' declares more voxels than fit in memory");
  }
  return volumes;
}

void WriteVolume(const FloatImage3* image, const std::string& componentType, const std::string& path)
{
  CheckExtension(path);
  ValidateImage(image, "Cannot write '" + path + "'");
  const bool known = DispatchComponentType(componentType, [&](auto tag) {
    using T = typename decltype(tag)::type;
    using OutputImage = itk::Image<T, 3>;
    auto output = OutputImage::New();
    output->CopyInformation(image);
    output->SetRegions(image->GetLargestPossibleRegion());
    output->Allocate();
    const size_t voxels = image->GetLargestPossibleRegion().GetNumberOfPixels();
    std::transform(image->GetBufferPointer(), image->GetBufferPointer() + voxels, output->GetBufferPointer(),
                   ConvertVoxel<T>);
    WriteImageFile(output.GetPointer(), path);
  });
  if (!known)
    throw std::invalid_argument("Unknown voxel component type '" + componentType + "'");
}

void WriteVolumeSeries(const std::vector<const FloatImage3*>& images, const std::string& componentType,
                       const std::string& path)
{
  CheckExtension(path);
  if (images.empty())
    throw DataError("Cannot write '" + path + "': no volumes");
  const FloatImage3* first = images.front();
  for (const FloatImage3* image : images)
  {
    ValidateImage(image, "Cannot write '" + path + "'");
    if (image->GetLargestPossibleRegion().GetSize() != first->GetLargestPossibleRegion().GetSize())
      throw DataError("Cannot write '" + path + "': the volumes differ in size");
  }
  const bool known = DispatchComponentType(componentType, [&](auto tag) {
    using T = typename decltype(tag)::type;
    using OutputImage = itk::Image<T, 4>;
    typename OutputImage::RegionType region;
    typename OutputImage::SpacingType spacing;
    typename OutputImage::PointType origin;
    typename OutputImage::DirectionType direction;
    direction.SetIdentity();
    for (unsigned d = 0; d < 3; ++d)
    {
      region.SetSize(d, first->GetLargestPossibleRegion().GetSize()[d]);
      spacing[d] = first->GetSpacing()[d];
      origin[d] = first->GetOrigin()[d];
      for (unsigned c = 0; c < 3; ++c)
        direction(d, c) = first->GetDirection()(d, c);
    }
    region.SetSize(3, images.size());
    spacing[3] = 1.0;
    origin[3] = 0.0;
    auto output = OutputImage::New();
    output->SetRegions(region);
    output->SetSpacing(spacing);
    output->SetOrigin(origin);
    output->SetDirection(direction);
    output->Allocate();
    const size_t voxels = first->GetLargestPossibleRegion().GetNumberOfPixels();
    T* out = output->GetBufferPointer();
    for (const FloatImage3* image : images)
      out = std::transform(image->GetBufferPointer(), image->GetBufferPointer() + voxels, out, ConvertVoxel<T>);
    WriteImageFile(output.GetPointer(), path);
  });
  if (!known)
    throw std::invalid_argument("Unknown voxel component type '" + componentType + "'");
}

} // namespace meshseg
