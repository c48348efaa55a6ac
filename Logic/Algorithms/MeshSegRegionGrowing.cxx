#include "MeshSegRegionGrowing.h"

#include "MeshSegFormat.h"
#include "MeshSegGeodesicContour.h"

#include <itkBinaryFillholeImageFilter.h>
#include <itkConfidenceConnectedImageFilter.h>
#include <itkImage.h>
#include <itkImageRegionConstIteratorWithIndex.h>
#include <itkRegionOfInterestImageFilter.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace meshseg {

namespace {

using Region = FloatImage3::RegionType;

Region BoxAround(const FloatImage3& image, const FloatImage3::IndexType& seed, double radius)
{
  FloatImage3::IndexType first;
  FloatImage3::SizeType size;
  for (unsigned a = 0; a < 3; ++a)
  {
    const auto reach = static_cast<itk::IndexValueType>(std::ceil(radius / image.GetSpacing()[a]));
    first[a] = seed[a] - reach;
    size[a] = static_cast<itk::SizeValueType>(2 * reach + 1);
  }
  Region box(first, size);
  box.Crop(image.GetLargestPossibleRegion());
  return box;
}

/// Does the region reach a face of the box (the image's border included: a region that fills a
/// crop to its border cannot be told from a leak)?
bool ReachesFaces(const FloatImage3& box)
{
  const Region region = box.GetLargestPossibleRegion();
  for (itk::ImageRegionConstIteratorWithIndex<FloatImage3> it(&box, region); !it.IsAtEnd(); ++it)
  {
    if (it.Get() == 0.0f)
      continue;
    for (unsigned a = 0; a < 3; ++a)
      if (it.GetIndex()[a] == region.GetIndex()[a] ||
          it.GetIndex()[a] == region.GetIndex()[a] + static_cast<itk::IndexValueType>(region.GetSize()[a]) - 1)
        return true;
  }
  return false;
}

GrownRegion GrowInBox(const FloatImage3& image, const FloatImage3::IndexType& seed, double radius,
                      const RegionGrowingSettings& settings, bool& leaked)
{
  const Region box = BoxAround(image, seed, radius);
  auto crop = itk::RegionOfInterestImageFilter<FloatImage3, FloatImage3>::New();
  crop->SetInput(&image);
  crop->SetRegionOfInterest(box);
  crop->Update();
  // The crop's index starts at 0 (its origin moves to the box's first voxel).
  FloatImage3::IndexType seedInBox;
  for (unsigned a = 0; a < 3; ++a)
    seedInBox[a] = seed[a] - box.GetIndex()[a];
  GrownRegion region;
  if (settings.method == GrowingMethod::GeodesicActiveContour)
    region.labelmap = GeodesicContourRegion(*crop->GetOutput(), seedInBox);
  else
  {
    auto grow = itk::ConfidenceConnectedImageFilter<FloatImage3, FloatImage3>::New();
    grow->SetInput(crop->GetOutput());
    grow->SetMultiplier(settings.multiplier);
    grow->SetNumberOfIterations(static_cast<unsigned>(settings.iterations));
    grow->SetInitialNeighborhoodRadius(static_cast<unsigned>(settings.neighbourhoodRadius));
    grow->SetReplaceValue(1.0f);
    grow->SetSeed(seedInBox);
    grow->Update();
    region.labelmap = grow->GetOutput();
    region.labelmap->DisconnectPipeline();
  }
  region.radius = radius;
  leaked = ReachesFaces(*region.labelmap);
  // Step 3: the cavities filled (ITK's fill-hole: background not connected to the box's border).
  auto fill = itk::BinaryFillholeImageFilter<FloatImage3>::New();
  fill->SetInput(region.labelmap);
  fill->SetForegroundValue(1.0f);
  fill->Update();
  region.labelmap = fill->GetOutput();
  region.labelmap->DisconnectPipeline();
  const float* v = region.labelmap->GetBufferPointer();
  region.voxels = static_cast<size_t>(std::count(v, v + region.labelmap->GetLargestPossibleRegion().GetNumberOfPixels(), 1.0f));
  return region;
}

} // namespace

GrowingMethod GrowingMethodFromName(const std::string& name)
{
  if (name == "confidence")
    return GrowingMethod::ConfidenceConnected;
  if (name == "geodesic")
    return GrowingMethod::GeodesicActiveContour;
  throw std::invalid_argument("The growing method must be 'confidence' or 'geodesic', got '" + name + "'");
}

GrownRegion GrowRegion(const FloatImage3& image, const Vec3& seed, const RegionGrowingSettings& settings)
{
  if (settings.radius && !(std::isfinite(*settings.radius) && *settings.radius > 0.0))
    throw std::invalid_argument("The growing radius must be a positive number of mm");
  if (!(std::isfinite(settings.multiplier) && settings.multiplier > 0.0))
    throw std::invalid_argument("The growing multiplier must be positive");
  if (settings.iterations < 0 || settings.neighbourhoodRadius < 0)
    throw std::invalid_argument("The growing iterations and neighbourhood radius must be >= 0");
  if (!(std::isfinite(seed[0]) && std::isfinite(seed[1]) && std::isfinite(seed[2])))
    throw std::invalid_argument("The seed must be finite");
  FloatImage3::PointType point;
  for (unsigned a = 0; a < 3; ++a)
    point[a] = seed[a];
  FloatImage3::IndexType index;
  if (!image.TransformPhysicalPointToIndex(point, index))
    throw std::invalid_argument("The seed " + Format("(%.1f, %.1f, %.1f)", seed[0], seed[1], seed[2]) +
                                " mm lies outside the image");
  std::vector<double> radii;
  if (settings.radius)
    radii = { *settings.radius };
  else
    for (double r = SmallestGrowingBox; r <= LargestGrowingBox; r *= 2.0)
      radii.push_back(r);
  GrownRegion region;
  bool leaked = true;
  for (const double radius : radii)
  {
    region = GrowInBox(image, index, radius, settings, leaked);
    if (!leaked)
      break;
  }
  if (leaked)
    throw std::runtime_error("The region grown from " + Format("(%.1f, %.1f, %.1f)", seed[0], seed[1], seed[2]) +
                             " mm leaks past its box (" + Format("%g", region.radius) +
                             " mm around the click): its intensities continue into the surroundings. Click nearer the "
                             "structure's centre, give a larger radius if the structure is larger, or start from a sphere");
  const int n = 2 * settings.neighbourhoodRadius + 1;
  if (region.voxels <= static_cast<size_t>(n * n * n))
    throw std::runtime_error("The region grown from " + Format("(%.1f, %.1f, %.1f)", seed[0], seed[1], seed[2]) +
                             " mm holds only the click's neighbourhood (" + std::to_string(region.voxels) +
                             " voxels): the image is flat or too noisy there");
  return region;
}

} // namespace meshseg
