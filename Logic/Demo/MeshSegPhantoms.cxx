#include "MeshSegPhantoms.h"

#include "MeshSegIcosphere.h"
#include "vtkMRMLMeshSegVolumeNode.h"
#include "vtkMRMLVolumeSequenceNode.h"
#include "vtkMeshSegScene.h"

#include <itkImage.h>
#include <itkSmoothingRecursiveGaussianImageFilter.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <stdexcept>

namespace meshseg {

namespace {

using Vec = OpenMesh::Vec3d;

/// Gaussian noise from a fixed-seed Mersenne Twister (fully specified by the C++ standard) and
/// the Box-Muller transform (std::normal_distribution differs between standard libraries).
class DeterministicNoise
{
public:
  explicit DeterministicNoise(unsigned seed) : Engine(seed) {}
  double Gaussian()
  {
    if (this->HasSpare)
    {
      this->HasSpare = false;
      return this->Spare;
    }
    const double u1 = (static_cast<double>(this->Engine()) + 0.5) / 4294967296.0;
    const double u2 = (static_cast<double>(this->Engine()) + 0.5) / 4294967296.0;
    const double radius = std::sqrt(-2.0 * std::log(u1));
    const double angle = 2.0 * M_PI * u2;
    this->Spare = radius * std::sin(angle);
    this->HasSpare = true;
    return radius * std::cos(angle);
  }

private:
  std::mt19937 Engine;
  bool HasSpare = false;
  double Spare = 0.0;
};

struct Ellipsoid
{
  Vec centre, semiAxes;
  bool Inside(const Vec& p) const
  {
    const Vec q = p - centre;
    const Vec s(q[0] / semiAxes[0], q[1] / semiAxes[1], q[2] / semiAxes[2]);
    return s.sqrnorm() < 1.0;
  }
  Vec SurfacePoint(const Vec& unitDirection) const
  {
    return centre + Vec(semiAxes[0] * unitDirection[0], semiAxes[1] * unitDirection[1], semiAxes[2] * unitDirection[2]);
  }
};

/// Star-shaped blob: radius R(u) = r0 (1 + 0.15 ux uy + 0.06 (3 uz^2 - 1) + 0.08 ux) along the unit
/// direction u from the centre (always between 0.7 r0 and 1.3 r0).
struct StarBlob
{
  Vec centre;
  double r0;
  double Radius(const Vec& u) const
  {
    return r0 * (1.0 + 0.15 * u[0] * u[1] + 0.06 * (3.0 * u[2] * u[2] - 1.0) + 0.08 * u[0]);
  }
  /// Distance outside the surface along the ray from the centre (negative inside), mm.
  double RadialDistance(const Vec& p) const
  {
    const Vec q = p - centre;
    const double r = q.norm();
    return r < 1e-12 ? -Radius(Vec(1, 0, 0)) : r - Radius(q / r);
  }
  bool Inside(const Vec& p) const { return RadialDistance(p) < 0.0; }
  Vec SurfacePoint(const Vec& u) const { return centre + Radius(u) * u; }
};

/// Level-5 icosphere mapped onto a surface through the unit directions of its vertices.
template <typename Shape> SurfaceMesh SurfaceOf(const Shape& shape)
{
  SurfaceMesh mesh = MakeIcosphere({ 0.0, 0.0, 0.0 }, 1.0, 5);
  for (const auto vh : mesh.vertices())
    mesh.set_point(vh, shape.SurfacePoint(mesh.point(vh)));
  mesh.update_normals();
  return mesh;
}

/// An image of the given size and spacing, identity direction, centred on the physical origin.
FloatImage3Pointer MakeCentredImage(const std::array<unsigned, 3>& size, const std::array<double, 3>& spacing)
{
  auto image = FloatImage3::New();
  FloatImage3::RegionType region;
  FloatImage3::SpacingType itkSpacing;
  FloatImage3::PointType origin;
  for (unsigned d = 0; d < 3; ++d)
  {
    region.SetSize(d, size[d]);
    itkSpacing[d] = spacing[d];
    origin[d] = -0.5 * (size[d] - 1) * spacing[d];
  }
  image->SetRegions(region);
  image->SetSpacing(itkSpacing);
  image->SetOrigin(origin);
  image->Allocate(true);
  return image;
}

/// Calls f(voxel offset, physical centre of the voxel) for every voxel.
void ForEachVoxel(const FloatImage3* image, const std::function<void(size_t, const Vec&)>& f)
{
  const auto size = image->GetLargestPossibleRegion().GetSize();
  const auto origin = image->GetOrigin();
  const auto spacing = image->GetSpacing();
  size_t offset = 0;
  for (size_t k = 0; k < size[2]; ++k)
    for (size_t j = 0; j < size[1]; ++j)
      for (size_t i = 0; i < size[0]; ++i, ++offset)
        f(offset, Vec(origin[0] + i * spacing[0], origin[1] + j * spacing[1], origin[2] + k * spacing[2]));
}

FloatImage3Pointer MakeLabelmap(const FloatImage3* like, const std::vector<std::pair<int, std::function<bool(const Vec&)>>>& inside)
{
  FloatImage3Pointer labelmap = MakeCentredImage(
    { static_cast<unsigned>(like->GetLargestPossibleRegion().GetSize()[0]),
      static_cast<unsigned>(like->GetLargestPossibleRegion().GetSize()[1]),
      static_cast<unsigned>(like->GetLargestPossibleRegion().GetSize()[2]) },
    { like->GetSpacing()[0], like->GetSpacing()[1], like->GetSpacing()[2] });
  float* labels = labelmap->GetBufferPointer();
  ForEachVoxel(labelmap, [&](size_t offset, const Vec& p) {
    for (const auto& [label, test] : inside)
      if (test(p))
      {
        labels[offset] = static_cast<float>(label);
        break;
      }
  });
  return labelmap;
}

void AddNoise(FloatImage3* image, DeterministicNoise& noise, const std::function<double(double)>& sigmaOf)
{
  float* voxels = image->GetBufferPointer();
  const size_t count = image->GetLargestPossibleRegion().GetNumberOfPixels();
  for (size_t v = 0; v < count; ++v)
    voxels[v] = static_cast<float>(voxels[v] + sigmaOf(voxels[v]) * noise.Gaussian());
}

} // namespace

Phantom MakeBrainTumourPhantom()
{
  const Ellipsoid structureA{ Vec(-18.0, 0.0, 0.0), Vec(20.0, 16.0, 14.0) };
  const Ellipsoid structureB{ Vec(16.0, 0.0, 0.0), Vec(14.0, 18.0, 16.0) }; // touches A at (2, 0, 0)
  const StarBlob tumour{ Vec(0.0, 36.0, 8.0), 10.0 };
  const double background = 200.0, brightnessA = 500.0, brightnessB = 800.0, brightnessTumour = 650.0;
  const double tumourBorderWidth = 2.5; // mm, the tanh profile's scale: a diffuse border

  Phantom phantom;
  phantom.name = BrainPhantomName;
  phantom.kind = "3d";
  phantom.componentType = "short";
  phantom.target = "tumour";
  PhantomFrame frame;
  frame.indexValue = "T1";
  frame.image = MakeCentredImage({ 128, 128, 48 }, { 0.9, 0.9, 2.0 });
  float* voxels = frame.image->GetBufferPointer();
  ForEachVoxel(frame.image, [&](size_t offset, const Vec& p) {
    double value = background * (1.0 + 0.1 * p[0] / 60.0 + 0.05 * std::sin(p[1] / 20.0)); // bias field
    if (structureA.Inside(p))
      value = brightnessA;
    else if (structureB.Inside(p))
      value = brightnessB;
    const double inTumour = 0.5 * (1.0 - std::tanh(tumour.RadialDistance(p) / tumourBorderWidth));
    value = (1.0 - inTumour) * value + inTumour * brightnessTumour;
    voxels[offset] = static_cast<float>(value);
  });
  DeterministicNoise noise(20240101);
  AddNoise(frame.image, noise, [](double) { return 20.0; });
  frame.labelmap = MakeLabelmap(frame.image, { { 1, [&](const Vec& p) { return structureA.Inside(p); } },
                                               { 2, [&](const Vec& p) { return structureB.Inside(p); } },
                                               { 3, [&](const Vec& p) { return tumour.Inside(p); } } });
  frame.structures.push_back({ "structure_a", 1, SurfaceOf(structureA) });
  frame.structures.push_back({ "structure_b", 2, SurfaceOf(structureB) });
  frame.structures.push_back({ "tumour", 3, SurfaceOf(tumour) });
  phantom.frames.push_back(std::move(frame));
  return phantom;
}

Phantom MakeBeatingVentriclePhantom(int timePoints)
{
  if (timePoints < 1 || timePoints > 100)
    throw std::invalid_argument("The number of time points must be in [1, 100]");
  const double blood = 600.0, myocardium = 250.0, background = 120.0;
  const double sliceThickness = 11.0;
  const int samplesPerSlice = 11; // partial volume: average over the slice thickness

  Phantom phantom;
  phantom.name = "lv_cine";
  phantom.kind = "time";
  phantom.componentType = "short";
  phantom.target = "lv_cavity";
  DeterministicNoise noise(20240202);
  for (int t = 0; t < timePoints; ++t)
  {
    // Contraction s in [0, 1]: 0 at end-diastole (t = 0), 1 at end-systole (half the cycle).
    const double s = 0.5 * (1.0 - std::cos(2.0 * M_PI * t / timePoints));
    const Ellipsoid cavity{ Vec(0.0, 0.0, 0.0), Vec(25.0 * (1 - 0.25 * s), 23.0 * (1 - 0.25 * s), 36.0 * (1 - 0.12 * s)) };
    const double wall = 9.0 + 4.0 * s; // the wall thickens as the ventricle contracts
    const Ellipsoid epicardium{ cavity.centre, cavity.semiAxes + Vec(wall, wall, wall) };

    PhantomFrame frame;
    char indexValue[32];
    std::snprintf(indexValue, sizeof(indexValue), "%.2f", 0.4 * t); // 0.4 s apart, as data set 3
    frame.indexValue = indexValue;
    frame.image = MakeCentredImage({ 96, 96, 10 }, { 1.5, 1.5, sliceThickness });
    float* voxels = frame.image->GetBufferPointer();
    ForEachVoxel(frame.image, [&](size_t offset, const Vec& centre) {
      double sum = 0.0;
      for (int sample = 0; sample < samplesPerSlice; ++sample)
      {
        const Vec p = centre + Vec(0.0, 0.0, sliceThickness * ((sample + 0.5) / samplesPerSlice - 0.5));
        sum += cavity.Inside(p) ? blood : epicardium.Inside(p) ? myocardium : background;
      }
      voxels[offset] = static_cast<float>(sum / samplesPerSlice);
    });
    AddNoise(frame.image, noise, [](double) { return 25.0; });
    frame.labelmap = MakeLabelmap(frame.image, { { 1, [&](const Vec& p) { return cavity.Inside(p); } },
                                                 { 2, [&](const Vec& p) { return epicardium.Inside(p); } } });
    frame.structures.push_back({ "lv_cavity", 1, SurfaceOf(cavity) });
    // The epicardial surface bounds labels 1 and 2 together.
    frame.structures.push_back({ "lv_epicardium", 2, SurfaceOf(epicardium) });
    phantom.frames.push_back(std::move(frame));
  }
  return phantom;
}

Phantom MakeMultiModalPhantom()
{
  const StarBlob organ{ Vec(-6.0, 0.0, 0.0), 25.0 };
  const Ellipsoid neighbour{ Vec(32.0, -18.0, 4.0), Vec(8.0, 10.0, 14.0) };
  struct Modality
  {
    const char* name;
    double background, organ, neighbour;
  };
  const Modality modalities[] = { { "CT", -100.0, 60.0, 150.0 }, { "MR-T2", 500.0, 180.0, 900.0 }, { "PET", 100.0, 800.0, 300.0 } };

  Phantom phantom;
  phantom.name = "multimodal";
  phantom.kind = "modality";
  phantom.componentType = "short";
  phantom.target = "organ";
  DeterministicNoise noise(20240303);
  FloatImage3Pointer labelmap;
  for (const Modality& modality : modalities)
  {
    PhantomFrame frame;
    frame.indexValue = modality.name;
    frame.image = MakeCentredImage({ 96, 96, 64 }, { 1.0, 1.0, 1.5 });
    float* voxels = frame.image->GetBufferPointer();
    ForEachVoxel(frame.image, [&](size_t offset, const Vec& p) {
      voxels[offset] = static_cast<float>(organ.Inside(p) ? modality.organ
                                          : neighbour.Inside(p) ? modality.neighbour
                                                                : modality.background);
    });
    const bool isPET = std::string(modality.name) == "PET";
    if (isPET)
    {
      // PET-like: 4 mm blur, then 4 x 4 x 2 voxel blocks (low resolution on the same grid).
      auto blur = itk::SmoothingRecursiveGaussianImageFilter<FloatImage3, FloatImage3>::New();
      blur->SetInput(frame.image);
      blur->SetSigma(4.0);
      blur->Update();
      FloatImage3Pointer blurred = blur->GetOutput();
      blurred->DisconnectPipeline();
      const auto size = blurred->GetLargestPossibleRegion().GetSize();
      const float* in = blurred->GetBufferPointer();
      const size_t bi = 4, bj = 4, bk = 2;
      for (size_t k0 = 0; k0 < size[2]; k0 += bk)
        for (size_t j0 = 0; j0 < size[1]; j0 += bj)
          for (size_t i0 = 0; i0 < size[0]; i0 += bi)
          {
            double sum = 0.0;
            size_t n = 0;
            for (size_t k = k0; k < std::min(k0 + bk, size[2]); ++k)
              for (size_t j = j0; j < std::min(j0 + bj, size[1]); ++j)
                for (size_t i = i0; i < std::min(i0 + bi, size[0]); ++i, ++n)
                  sum += in[(k * size[1] + j) * size[0] + i];
            for (size_t k = k0; k < std::min(k0 + bk, size[2]); ++k)
              for (size_t j = j0; j < std::min(j0 + bj, size[1]); ++j)
                for (size_t i = i0; i < std::min(i0 + bi, size[0]); ++i)
                  voxels[(k * size[1] + j) * size[0] + i] = static_cast<float>(sum / n);
          }
      AddNoise(frame.image, noise, [](double value) { return 2.0 * std::sqrt(std::max(value, 1.0)); });
    }
    else
      AddNoise(frame.image, noise, [&](double) { return std::string(modality.name) == "CT" ? 15.0 : 25.0; });
    if (!labelmap)
      labelmap = MakeLabelmap(frame.image, { { 1, [&](const Vec& p) { return organ.Inside(p); } },
                                             { 2, [&](const Vec& p) { return neighbour.Inside(p); } } });
    frame.labelmap = labelmap; // registered volumes share one ground truth
    frame.structures.push_back({ "organ", 1, SurfaceOf(organ) });
    frame.structures.push_back({ "neighbour", 2, SurfaceOf(neighbour) });
    phantom.frames.push_back(std::move(frame));
  }
  return phantom;
}

vtkMRMLVolumeSequenceNode* AddPhantomSequence(vtkMeshSegScene* scene, const Phantom& phantom)
{
  if (!scene)
    throw std::invalid_argument("No scene");
  auto sequence = vtkSmartPointer<vtkMRMLVolumeSequenceNode>::New();
  sequence->SetName(phantom.name);
  sequence->SetKind(phantom.kind == "modality" ? vtkMRMLVolumeSequenceNode::Kind::Modality
                                               : vtkMRMLVolumeSequenceNode::Kind::Time);
  vtkMeshSegSceneBatch batch(scene);
  for (size_t f = 0; f < phantom.frames.size(); ++f)
  {
    auto volume = vtkSmartPointer<vtkMRMLMeshSegVolumeNode>::New();
    volume->SetName(phantom.name + "_" + std::to_string(f));
    volume->SetImage(phantom.frames[f].image);
    scene->AddNode(volume);
    sequence->AddItem(volume, phantom.frames[f].indexValue);
  }
  scene->AddNode(sequence);
  return sequence;
}

} // namespace meshseg
