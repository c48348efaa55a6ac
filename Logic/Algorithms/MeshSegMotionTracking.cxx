#include "MeshSegMotionTracking.h"

#include "MeshSegErrors.h"
#include "MeshSegImageGeometry.h"

#include <itkDiffeomorphicDemonsRegistrationFilter.h>
#include <itkImage.h>
#include <itkMultiResolutionPDEDeformableRegistration.h>
#include <itkRegionOfInterestImageFilter.h>
#include <itkSmoothingRecursiveGaussianImageFilter.h>
#include <itkVectorLinearInterpolateImageFunction.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace meshseg {

namespace {

using Field = itk::Image<itk::Vector<float, 3>, 3>;
using ITKDemons = itk::DiffeomorphicDemonsRegistrationFilter<FloatImage3, FloatImage3, Field>;

/// ITK's demons, with the field and each update smoothed by a recursive Gaussian (Deriche; ITK's
/// SmoothingRecursiveGaussianImageFilter) instead of ITK's truncated discrete Gaussian applied as
/// a neighbourhood operator: perf showed that operator taking 59 % of Track Mesh's time, and the
/// recursive filter's cost does not grow with the width. The deviations stay in voxels, as ITK's.
/// An axis of fewer than four voxels (a thick-slice axis on a coarse level), which the recursive
/// filter cannot take, is smoothed by ITK's operator.
class Demons : public ITKDemons
{
public:
  using Self = Demons;
  using Pointer = itk::SmartPointer<Self>;
  itkNewMacro(Self);

protected:
  void SmoothDisplacementField() override
  {
    if (!Recursive(*this->GetOutput()))
      return ITKDemons::SmoothDisplacementField();
    this->GraftOutput(Smoothed(*this->GetOutput(), this->GetStandardDeviations()));
  }
  void SmoothUpdateField() override
  {
    Field& update = *this->GetUpdateBuffer();
    if (!Recursive(update))
      return ITKDemons::SmoothUpdateField();
    update.SetPixelContainer(Smoothed(update, this->GetUpdateFieldStandardDeviations())->GetPixelContainer());
  }

private:
  static bool Recursive(const Field& field)
  {
    const auto& size = field.GetBufferedRegion().GetSize();
    return size[0] >= 4 && size[1] >= 4 && size[2] >= 4;
  }
  static Field::Pointer Smoothed(const Field& field, const StandardDeviationsType& voxels)
  {
    using Smoother = itk::SmoothingRecursiveGaussianImageFilter<Field, Field>;
    auto smoother = Smoother::New();
    smoother->SetInput(&field);
    Smoother::SigmaArrayType sigma;
    for (unsigned c = 0; c < 3; ++c)
      sigma[c] = voxels[c] * field.GetSpacing()[c]; // the filter works in mm
    smoother->SetSigmaArray(sigma);
    smoother->Update();
    return smoother->GetOutput();
  }
};

using MultiResolution = itk::MultiResolutionPDEDeformableRegistration<FloatImage3, FloatImage3, Field, float>;
constexpr unsigned PyramidLevels = 3;

/// The index region of the mesh's bounding box grown by \p margin mm, clipped to the image.
FloatImage3::RegionType MeshRegion(const FloatImage3& image, const SurfaceMesh& mesh, double margin)
{
  const auto& whole = image.GetLargestPossibleRegion();
  double low[3] = { INFINITY, INFINITY, INFINITY }, high[3] = { -INFINITY, -INFINITY, -INFINITY };
  for (const auto v : mesh.vertices())
  {
    const Vec3& p = mesh.point(v);
    itk::Point<double, 3> point;
    for (int c = 0; c < 3; ++c)
      point[c] = p[c];
    const auto index = image.TransformPhysicalPointToContinuousIndex<double>(point);
    for (int c = 0; c < 3; ++c)
    {
      low[c] = std::min(low[c], index[c]);
      high[c] = std::max(high[c], index[c]);
    }
  }
  FloatImage3::IndexType start;
  FloatImage3::SizeType size;
  for (unsigned c = 0; c < 3; ++c)
  {
    const double grow = margin / image.GetSpacing()[c];
    const auto first = static_cast<long long>(whole.GetIndex()[c]);
    const auto last = first + static_cast<long long>(whole.GetSize()[c]) - 1;
    const long long from = std::max(first, static_cast<long long>(std::floor(low[c] - grow)));
    const long long to = std::min(last, static_cast<long long>(std::ceil(high[c] + grow)));
    if (!(low[c] <= high[c]) || to < from)
      throw std::invalid_argument("Motion tracking: the mesh lies outside the volume");
    start[c] = from;
    size[c] = static_cast<itk::SizeValueType>(to - from + 1);
  }
  return FloatImage3::RegionType(start, size);
}

FloatImage3::Pointer Crop(const FloatImage3& image, const FloatImage3::RegionType& region)
{
  auto roi = itk::RegionOfInterestImageFilter<FloatImage3, FloatImage3>::New();
  roi->SetInput(&image);
  roi->SetRegionOfInterest(region);
  roi->Update();
  return roi->GetOutput();
}

} // namespace

void ValidateMotionTrackingSettings(const MotionTrackingSettings& s)
{
  if (s.iterations < 1 || s.iterations > 1000)
    throw std::invalid_argument("Motion tracking: iterations must be 1 to 1000, got " + std::to_string(s.iterations));
  if (!(s.smoothing > 0.0) || !std::isfinite(s.smoothing))
    throw std::invalid_argument("Motion tracking: the smoothing must be a positive number of mm");
  if (!(s.updateSmoothing >= 0.0 && s.updateSmoothing <= 10.0))
    throw std::invalid_argument("Motion tracking: the update smoothing must be 0 to 10 voxels");
  if (!(s.margin >= 0.0) || !std::isfinite(s.margin))
    throw std::invalid_argument("Motion tracking: the margin must be a non-negative number of mm");
}

std::vector<Vec3> TrackVertices(const FloatImage3& fixed, const FloatImage3& moving, const SurfaceMesh& mesh,
                                const MotionTrackingSettings& settings, const std::atomic<bool>* cancel)
{
  ValidateMotionTrackingSettings(settings);
  std::string difference;
  if (!SameImageGeometry(fixed, moving, &difference))
    throw std::invalid_argument("Motion tracking needs two volumes of the same geometry (" + difference + ")");
  if (mesh.n_vertices() == 0)
    throw std::invalid_argument("Motion tracking: the mesh has no vertices");
  const FloatImage3::RegionType region = MeshRegion(fixed, mesh, settings.margin);

  const FloatImage3::Pointer fixedCrop = Crop(fixed, region), movingCrop = Crop(moving, region);
  auto demons = Demons::New();
  demons->SetUseGradientType(Demons::GradientType::Symmetric);
  Demons::StandardDeviationsType deviations;
  for (unsigned c = 0; c < 3; ++c)
    deviations[c] = std::max(1.0, settings.smoothing / fixed.GetSpacing()[c]); // voxels, and at least one
  demons->SetStandardDeviations(deviations);
  demons->SmoothDisplacementFieldOn();
  demons->SetSmoothUpdateField(settings.updateSmoothing > 0.0);
  if (settings.updateSmoothing > 0.0)
  {
    Demons::StandardDeviationsType update;
    update.Fill(settings.updateSmoothing); // voxels: the forces' noise is per voxel
    demons->SetUpdateFieldStandardDeviations(update);
  }

  // Coarse to fine: a flat region has no force of its own, and on the full grid the smoothing
  // fills it from the edges only slowly; on a coarser grid the same iterations reach further.
  auto levels = MultiResolution::New();
  levels->SetRegistrationFilter(demons);
  levels->SetFixedImage(fixedCrop);
  levels->SetMovingImage(movingCrop);
  const unsigned count = PyramidLevels;
  levels->SetNumberOfLevels(count);
  MultiResolution::FixedImagePyramidType::ScheduleType schedule(count, 3);
  const double finest = std::min({ fixed.GetSpacing()[0], fixed.GetSpacing()[1], fixed.GetSpacing()[2] });
  for (unsigned level = 0; level < count; ++level)
    for (unsigned c = 0; c < 3; ++c)
    {
      // Halve each level, but not along a thick-slice axis, nor below 8 voxels.
      unsigned factor = 1u << (count - 1 - level);
      if (fixed.GetSpacing()[c] > 2.0 * finest)
        factor = 1;
      while (factor > 1 && region.GetSize()[c] / factor < 8)
        factor /= 2;
      schedule[level][c] = factor;
    }
  levels->GetModifiableFixedImagePyramid()->SetSchedule(schedule);
  levels->GetModifiableMovingImagePyramid()->SetSchedule(schedule);
  std::vector<unsigned> iterations(count, static_cast<unsigned>(settings.iterations));
  levels->SetNumberOfIterations(iterations.data());
  bool cancelled = false;
  if (cancel)
    demons->AddObserver(itk::IterationEvent(), [&](const itk::EventObject&) {
      if (*cancel && !cancelled)
      {
        cancelled = true;
        demons->StopRegistration();
        levels->StopRegistration();
      }
    });
  levels->Update();
  if (cancelled)
    throw OperationCancelled();
  const Field* field = levels->GetOutput();

  auto interpolate = itk::VectorLinearInterpolateImageFunction<Field, double>::New();
  interpolate->SetInputImage(field);
  std::vector<Vec3> displacement(mesh.n_vertices());
  for (const auto v : mesh.vertices())
  {
    const Vec3& p = mesh.point(v);
    itk::Point<double, 3> point;
    for (int c = 0; c < 3; ++c)
      point[c] = p[c];
    auto index = field->TransformPhysicalPointToContinuousIndex<double>(point);
    const auto& r = field->GetLargestPossibleRegion();
    for (unsigned c = 0; c < 3; ++c) // a vertex outside the volume takes the field at its border
      index[c] = std::clamp(index[c], static_cast<double>(r.GetIndex()[c]),
                            static_cast<double>(r.GetIndex()[c] + static_cast<long long>(r.GetSize()[c]) - 1));
    const auto d = interpolate->EvaluateAtContinuousIndex(index);
    displacement[static_cast<size_t>(v.idx())] = Vec3(d[0], d[1], d[2]);
  }
  return displacement;
}

} // namespace meshseg
