// Volume node: image validation and the index <-> physical mapping.
#include "MeshSegErrors.h"
#include "vtkMRMLMeshSegVolumeNode.h"

#include <gtest/gtest.h>
#include <itkImage.h>
#include <vtkNew.h>

using meshseg::FloatImage3;

namespace {

FloatImage3::Pointer MakeImage(const std::array<size_t, 3>& size, const std::array<double, 3>& spacing,
                               const std::array<double, 3>& origin, double angleDegrees = 0.0)
{
  auto image = FloatImage3::New();
  FloatImage3::RegionType region;
  region.SetSize({ { size[0], size[1], size[2] } });
  image->SetRegions(region);
  image->SetSpacing(spacing.data());
  image->SetOrigin(origin.data());
  FloatImage3::DirectionType direction;
  direction.SetIdentity();
  const double a = angleDegrees * M_PI / 180.0;
  direction(1, 1) = std::cos(a);
  direction(1, 2) = -std::sin(a);
  direction(2, 1) = std::sin(a);
  direction(2, 2) = std::cos(a);
  image->SetDirection(direction);
  image->Allocate(true);
  return image;
}

} // namespace

TEST(vtkMRMLMeshSegVolumeNode, IndexToPhysicalFollowsOriginDirectionAndSpacing)
{
  vtkNew<vtkMRMLMeshSegVolumeNode> volume;
  volume->SetImage(MakeImage({ 10, 20, 30 }, { 0.9, 0.8, 2.0 }, { 1.0, -2.0, 3.0 }, 90.0));
  // physical = origin + direction * (spacing .* index); direction turns J into +z and K into -y.
  const auto p = volume->IndexToPhysical({ 2.0, 3.0, 4.0 });
  EXPECT_NEAR(p[0], 1.0 + 0.9 * 2.0, 1e-12);
  EXPECT_NEAR(p[1], -2.0 - 2.0 * 4.0, 1e-12);
  EXPECT_NEAR(p[2], 3.0 + 0.8 * 3.0, 1e-12);
  const auto ijk = volume->PhysicalToIndex(p);
  EXPECT_NEAR(ijk[0], 2.0, 1e-12);
  EXPECT_NEAR(ijk[1], 3.0, 1e-12);
  EXPECT_NEAR(ijk[2], 4.0, 1e-12);
  EXPECT_EQ(volume->GetDimensions()[2], 30u);
}

TEST(vtkMRMLMeshSegVolumeNode, InvalidImagesAreRefusedAndTheNodeKeepsItsImage)
{
  vtkNew<vtkMRMLMeshSegVolumeNode> volume;
  auto good = MakeImage({ 4, 4, 4 }, { 1, 1, 1 }, { 0, 0, 0 });
  volume->SetImage(good);
  EXPECT_THROW(volume->SetImage(MakeImage({ 4, 0, 4 }, { 1, 1, 1 }, { 0, 0, 0 })), meshseg::DataError);
  auto sheared = MakeImage({ 4, 4, 4 }, { 1, 1, 1 }, { 0, 0, 0 });
  auto direction = sheared->GetDirection();
  direction(0, 1) = 0.3;
  sheared->SetDirection(direction);
  EXPECT_THROW(volume->SetImage(sheared), meshseg::DataError);
  EXPECT_THROW(volume->SetImage(nullptr), meshseg::DataError);
  EXPECT_EQ(volume->GetImage(), good.GetPointer());
  EXPECT_THROW(volume->SetOriginalComponentType("quaternion"), std::invalid_argument);
  EXPECT_EQ(volume->GetOriginalComponentType(), "float");
}

TEST(vtkMRMLMeshSegVolumeNode, SameGeometryIsDetected)
{
  vtkNew<vtkMRMLMeshSegVolumeNode> a, b, c, d;
  a->SetImage(MakeImage({ 8, 8, 4 }, { 1, 1, 2 }, { 0, 0, 0 }));
  b->SetImage(MakeImage({ 8, 8, 4 }, { 1, 1, 2 }, { 0, 0, 1e-6 }));
  c->SetImage(MakeImage({ 8, 8, 4 }, { 1, 1, 2.5 }, { 0, 0, 0 }));
  d->SetImage(MakeImage({ 8, 8, 4 }, { 1, 1, 2 }, { 0, 0, 0 }, 10.0));
  std::string difference;
  EXPECT_TRUE(a->HasSameGeometry(b));
  EXPECT_FALSE(a->HasSameGeometry(c, &difference));
  EXPECT_EQ(difference, "spacings differ");
  EXPECT_FALSE(a->HasSameGeometry(d, &difference));
  EXPECT_EQ(difference, "directions differ");
}
