// Synthetic phantoms: bit-for-bit determinism and ground truth that agrees with itself (labelmap
// versus meshes) and with the images (contrast, touching structures, diffuse border, beating,
// modalities).
#include "MeshSegPhantoms.h"
#include "MeshSegTestUtilities.h"

#include <gtest/gtest.h>
#include <itkImage.h>

#include <cstring>
#include <functional>

using namespace meshseg;
using meshseg::testing::EnclosedVolume;
using meshseg::testing::WindingNumber;

namespace {

size_t VoxelCount(const FloatImage3* image) { return image->GetLargestPossibleRegion().GetNumberOfPixels(); }

bool SameVoxels(const FloatImage3* a, const FloatImage3* b)
{
  return VoxelCount(a) == VoxelCount(b) &&
    std::memcmp(a->GetBufferPointer(), b->GetBufferPointer(), sizeof(float) * VoxelCount(a)) == 0;
}

struct Grid
{
  explicit Grid(const FloatImage3* image) : Image(image), Size(image->GetLargestPossibleRegion().GetSize()) {}
  size_t Offset(size_t i, size_t j, size_t k) const { return (k * Size[1] + j) * Size[0] + i; }
  float At(size_t i, size_t j, size_t k) const { return Image->GetBufferPointer()[Offset(i, j, k)]; }
  OpenMesh::Vec3d Centre(size_t i, size_t j, size_t k) const
  {
    const auto o = Image->GetOrigin();
    const auto s = Image->GetSpacing();
    return OpenMesh::Vec3d(o[0] + i * s[0], o[1] + j * s[1], o[2] + k * s[2]);
  }
  /// Calls f(i, j, k) for voxels where `inside` differs from a face neighbour's.
  void ForEachBoundaryVoxel(const std::function<bool(float)>& inside, const std::function<void(size_t, size_t, size_t)>& f) const
  {
    for (size_t k = 0; k < Size[2]; ++k)
      for (size_t j = 0; j < Size[1]; ++j)
        for (size_t i = 0; i < Size[0]; ++i)
        {
          const bool in = inside(At(i, j, k));
          const bool differs = (i > 0 && inside(At(i - 1, j, k)) != in) || (i + 1 < Size[0] && inside(At(i + 1, j, k)) != in) ||
            (j > 0 && inside(At(i, j - 1, k)) != in) || (j + 1 < Size[1] && inside(At(i, j + 1, k)) != in) ||
            (k > 0 && inside(At(i, j, k - 1)) != in) || (k + 1 < Size[2] && inside(At(i, j, k + 1)) != in);
          if (differs)
            f(i, j, k);
        }
  }
  const FloatImage3* Image;
  FloatImage3::SizeType Size;
};

/// Fraction of the labelmap's boundary voxels (both sides) whose inside-ness agrees with the
/// ground truth mesh's winding number at the voxel centre; a sample of up to 300 voxels.
double BoundaryAgreement(const PhantomFrame& frame, const PhantomStructure& structure, const std::function<bool(float)>& inside)
{
  const Grid grid(frame.labelmap);
  std::vector<std::array<size_t, 3>> boundary;
  grid.ForEachBoundaryVoxel(inside, [&](size_t i, size_t j, size_t k) { boundary.push_back({ i, j, k }); });
  EXPECT_GT(boundary.size(), 100u) << structure.name;
  const size_t stride = std::max<size_t>(1, boundary.size() / 300);
  size_t agree = 0, tested = 0;
  for (size_t b = 0; b < boundary.size(); b += stride, ++tested)
  {
    const auto [i, j, k] = boundary[b];
    const bool meshInside = WindingNumber(structure.surface, grid.Centre(i, j, k)) > 0.5;
    agree += meshInside == inside(grid.At(i, j, k));
  }
  return static_cast<double>(agree) / tested;
}

double LabelVolume(const PhantomFrame& frame, const std::function<bool(float)>& inside)
{
  const float* labels = frame.labelmap->GetBufferPointer();
  const size_t n = std::count_if(labels, labels + VoxelCount(frame.labelmap), inside);
  const auto s = frame.labelmap->GetSpacing();
  return n * s[0] * s[1] * s[2];
}

double MeanWhere(const PhantomFrame& frame, const std::function<bool(float)>& select)
{
  const float* labels = frame.labelmap->GetBufferPointer();
  const float* voxels = frame.image->GetBufferPointer();
  double sum = 0.0;
  size_t n = 0;
  for (size_t v = 0; v < VoxelCount(frame.image); ++v)
    if (select(labels[v]))
    {
      sum += voxels[v];
      ++n;
    }
  return sum / n;
}

/// Mean intensity of the label-0 voxels that touch a voxel of the given label.
double OuterShellMean(const PhantomFrame& frame, float label)
{
  const Grid labels(frame.labelmap), image(frame.image);
  double sum = 0.0;
  size_t n = 0;
  labels.ForEachBoundaryVoxel([&](float l) { return l == label; }, [&](size_t i, size_t j, size_t k) {
    if (labels.At(i, j, k) == 0.0f)
    {
      sum += image.At(i, j, k);
      ++n;
    }
  });
  return sum / n;
}

} // namespace

TEST(MeshSegPhantoms, GenerationIsBitForBitDeterministic)
{
  for (auto make : { +[] { return MakeBrainTumourPhantom(); }, +[] { return MakeBeatingVentriclePhantom(3); },
                     +[] { return MakeMultiModalPhantom(); } })
  {
    const Phantom a = make(), b = make();
    ASSERT_EQ(a.frames.size(), b.frames.size());
    for (size_t f = 0; f < a.frames.size(); ++f)
    {
      EXPECT_TRUE(SameVoxels(a.frames[f].image, b.frames[f].image)) << a.name;
      EXPECT_TRUE(SameVoxels(a.frames[f].labelmap, b.frames[f].labelmap)) << a.name;
      for (size_t s = 0; s < a.frames[f].structures.size(); ++s)
        for (const auto vh : a.frames[f].structures[s].surface.vertices())
          ASSERT_EQ(a.frames[f].structures[s].surface.point(vh), b.frames[f].structures[s].surface.point(vh));
    }
  }
}

TEST(MeshSegPhantoms, BrainLabelmapAgreesWithTheGroundTruthMeshes)
{
  const Phantom phantom = MakeBrainTumourPhantom();
  ASSERT_EQ(phantom.frames.size(), 1u);
  const PhantomFrame& frame = phantom.frames.front();
  const auto spacing = frame.image->GetSpacing();
  EXPECT_DOUBLE_EQ(spacing[0], 0.9);
  EXPECT_DOUBLE_EQ(spacing[2], 2.0);
  ASSERT_EQ(frame.structures.size(), 3u);
  for (const PhantomStructure& structure : frame.structures)
  {
    const float label = static_cast<float>(structure.label);
    auto inside = [label](float l) { return l == label; };
    EXPECT_GE(BoundaryAgreement(frame, structure, inside), 0.99) << structure.name;
    const double meshVolume = EnclosedVolume(structure.surface);
    EXPECT_NEAR(LabelVolume(frame, inside) / meshVolume, 1.0, 0.02) << structure.name;
  }
}

TEST(MeshSegPhantoms, BrainStructuresTouchAndDifferInBrightness)
{
  const Phantom phantom = MakeBrainTumourPhantom();
  const PhantomFrame& frame = phantom.frames.front();
  const Grid labels(frame.labelmap);
  size_t touching = 0;
  labels.ForEachBoundaryVoxel([](float l) { return l == 1.0f; }, [&](size_t i, size_t j, size_t k) {
    touching += labels.At(i, j, k) == 1.0f && i + 1 < labels.Size[0] && labels.At(i + 1, j, k) == 2.0f;
  });
  EXPECT_GT(touching, 0u) << "structure A (label 1) and B (label 2) share a face somewhere";

  const double background = MeanWhere(frame, [](float l) { return l == 0.0f; });
  const double a = MeanWhere(frame, [](float l) { return l == 1.0f; });
  const double b = MeanWhere(frame, [](float l) { return l == 2.0f; });
  EXPECT_NEAR(background, 200.0, 20.0);
  EXPECT_NEAR(a, 500.0, 5.0);
  EXPECT_NEAR(b, 800.0, 5.0);
  // A sharp border: the voxels just outside A look like background. The tumour's border is diffuse:
  // just outside it the intensity is still well above the background.
  EXPECT_LT(OuterShellMean(frame, 1.0f) - background, 50.0);
  EXPECT_GT(OuterShellMean(frame, 3.0f) - background, 100.0);
}

TEST(MeshSegPhantoms, VentricleBeatsWithThickSlices)
{
  const Phantom phantom = MakeBeatingVentriclePhantom(25);
  ASSERT_EQ(phantom.frames.size(), 25u);
  EXPECT_EQ(phantom.kind, "time");
  const auto size = phantom.frames[0].image->GetLargestPossibleRegion().GetSize();
  EXPECT_EQ(size[2], 10u);
  EXPECT_DOUBLE_EQ(phantom.frames[0].image->GetSpacing()[2], 11.0);
  std::vector<double> volumes;
  for (const PhantomFrame& frame : phantom.frames)
  {
    ASSERT_EQ(frame.structures.front().name, "lv_cavity");
    volumes.push_back(EnclosedVolume(frame.structures.front().surface));
  }
  EXPECT_LT(volumes[12], 0.7 * volumes[0]) << "end-systole is at least 30% smaller";
  EXPECT_NEAR(volumes[1] / volumes[24], 1.0, 1e-9) << "one beat over the sequence";
  for (int t : { 0, 12 })
  {
    const PhantomFrame& frame = phantom.frames[t];
    EXPECT_GE(BoundaryAgreement(frame, frame.structures[0], [](float l) { return l == 1.0f; }), 0.99);
    EXPECT_GE(BoundaryAgreement(frame, frame.structures[1], [](float l) { return l == 1.0f || l == 2.0f; }), 0.99);
    EXPECT_GT(MeanWhere(frame, [](float l) { return l == 1.0f; }), MeanWhere(frame, [](float l) { return l == 0.0f; }) + 200.0);
  }
  EXPECT_LT(LabelVolume(phantom.frames[12], [](float l) { return l == 1.0f; }),
            0.8 * LabelVolume(phantom.frames[0], [](float l) { return l == 1.0f; }));
}

TEST(MeshSegPhantoms, ModalitiesShareOneGridAndDifferInContrastAndResolution)
{
  const Phantom phantom = MakeMultiModalPhantom();
  ASSERT_EQ(phantom.frames.size(), 3u);
  EXPECT_EQ(phantom.frames[0].indexValue, "CT");
  EXPECT_EQ(phantom.frames[1].indexValue, "MR-T2");
  EXPECT_EQ(phantom.frames[2].indexValue, "PET");
  for (const PhantomFrame& frame : phantom.frames)
  {
    EXPECT_EQ(frame.image->GetLargestPossibleRegion(), phantom.frames[0].image->GetLargestPossibleRegion());
    EXPECT_EQ(frame.image->GetSpacing(), phantom.frames[0].image->GetSpacing());
    EXPECT_EQ(frame.image->GetOrigin(), phantom.frames[0].image->GetOrigin());
    EXPECT_EQ(frame.labelmap.GetPointer(), phantom.frames[0].labelmap.GetPointer());
  }
  const PhantomFrame& ct = phantom.frames[0];
  for (const PhantomStructure& structure : ct.structures)
  {
    const float label = static_cast<float>(structure.label);
    auto inside = [label](float l) { return l == label; };
    EXPECT_GE(BoundaryAgreement(ct, structure, inside), 0.99) << structure.name;
    EXPECT_NEAR(LabelVolume(ct, inside) / EnclosedVolume(structure.surface), 1.0, 0.02) << structure.name;
  }
  auto organ = [](const PhantomFrame& f) { return MeanWhere(f, [](float l) { return l == 1.0f; }); };
  auto background = [](const PhantomFrame& f) { return MeanWhere(f, [](float l) { return l == 0.0f; }); };
  EXPECT_GT(organ(phantom.frames[0]), background(phantom.frames[0]) + 100.0) << "CT: organ brighter";
  EXPECT_LT(organ(phantom.frames[1]), background(phantom.frames[1]) - 100.0) << "MR-T2: inverted contrast";
  EXPECT_GT(organ(phantom.frames[2]), background(phantom.frames[2]) + 100.0) << "PET: uptake in the organ";

  // Edge sharpness: the step between face neighbours across the organ border, relative to the
  // contrast, is near 1 for CT and small for the blurred, blocky PET.
  auto sharpness = [&](const PhantomFrame& f) {
    const Grid labels(f.labelmap), image(f.image);
    double sum = 0.0;
    size_t n = 0;
    for (size_t k = 0; k < labels.Size[2]; ++k)
      for (size_t j = 0; j < labels.Size[1]; ++j)
        for (size_t i = 0; i + 1 < labels.Size[0]; ++i)
          if ((labels.At(i, j, k) == 1.0f) != (labels.At(i + 1, j, k) == 1.0f) && labels.At(i, j, k) != 2.0f &&
              labels.At(i + 1, j, k) != 2.0f)
          {
            sum += std::abs(image.At(i, j, k) - image.At(i + 1, j, k));
            ++n;
          }
    return sum / n / std::abs(organ(f) - background(f));
  };
  EXPECT_GT(sharpness(phantom.frames[0]), 0.8);
  EXPECT_LT(sharpness(phantom.frames[2]), 0.5);
}

TEST(MeshSegPhantoms, BadTimePointCountThrows)
{
  EXPECT_THROW(MakeBeatingVentriclePhantom(0), std::invalid_argument);
  EXPECT_THROW(MakeBeatingVentriclePhantom(101), std::invalid_argument);
}
