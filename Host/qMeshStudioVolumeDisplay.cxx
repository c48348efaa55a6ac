#include "qMeshStudioVolumeDisplay.h"

#include "vtkMRMLMeshSegVolumeNode.h"

#include <itkImage.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkImageProperty.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <algorithm>
#include <cmath>
#include <vector>

qMeshStudioVolumeDisplay::qMeshStudioVolumeDisplay(vtkMRMLMeshSegVolumeNode* volume)
  : Volume(volume)
{
  vtkMRMLMeshSegVolumeNode::ImageType* itkImage = volume->GetImage();
  this->Voxels = itkImage;
  const auto dims = volume->GetDimensions();
  const auto spacing = volume->GetSpacing();
  const auto origin = volume->GetOrigin();
  const auto direction = volume->GetDirection();
  const size_t count = dims[0] * dims[1] * dims[2];

  // The voxels are shared with the ITK image: the array does not own them; this display keeps
  // the image alive.
  vtkNew<vtkFloatArray> voxels;
  voxels->SetArray(itkImage->GetBufferPointer(), static_cast<vtkIdType>(count), /*save=*/1);
  voxels->SetName("voxels");
  this->Image = vtkSmartPointer<vtkImageData>::New();
  this->Image->SetDimensions(static_cast<int>(dims[0]), static_cast<int>(dims[1]), static_cast<int>(dims[2]));
  this->Image->SetSpacing(spacing[0], spacing[1], spacing[2]);
  this->Image->SetOrigin(0, 0, 0);
  this->Image->GetPointData()->SetScalars(voxels);

  this->ImageToWorld = vtkSmartPointer<vtkMatrix4x4>::New();
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
      this->ImageToWorld->SetElement(r, c, direction[r][c]);
    this->ImageToWorld->SetElement(r, 3, origin[r]);
  }

  // Range and percentiles from a sample of at most about a million voxels.
  const float* data = itkImage->GetBufferPointer();
  const size_t stride = std::max<size_t>(1, count / 1000000);
  std::vector<float> sample;
  sample.reserve(count / stride + 1);
  for (size_t i = 0; i < count; i += stride)
    if (std::isfinite(data[i]))
      sample.push_back(data[i]);
  if (!sample.empty())
  {
    auto at = [&](double q) {
      const size_t n = static_cast<size_t>(q * static_cast<double>(sample.size() - 1));
      std::nth_element(sample.begin(), sample.begin() + static_cast<std::ptrdiff_t>(n), sample.end());
      return static_cast<double>(sample[n]);
    };
    this->Range[0] = at(0.0);
    this->Range[1] = at(1.0);
    this->Percentiles[0] = at(0.01);
    this->Percentiles[1] = at(0.99);
  }
  if (this->Percentiles[1] <= this->Percentiles[0])
  {
    this->Percentiles[0] = this->Range[0];
    this->Percentiles[1] = std::max(this->Range[1], this->Range[0] + 1.0);
  }
  this->Property = vtkSmartPointer<vtkImageProperty>::New();
  this->Property->SetInterpolationTypeToLinear();
  this->applyPreset(this->presets()[0]);
}

qMeshStudioVolumeDisplay::~qMeshStudioVolumeDisplay() = default;

std::array<qMeshStudioVolumeDisplay::Preset, 6> qMeshStudioVolumeDisplay::presets() const
{
  const double p0 = this->Percentiles[0], p1 = this->Percentiles[1];
  const double r0 = this->Range[0], r1 = std::max(this->Range[1], this->Range[0] + 1.0);
  return { { { "Auto (1st to 99th percentile)", p1 - p0, 0.5 * (p0 + p1) },
             { "Full range", r1 - r0, 0.5 * (r0 + r1) },
             { "CT soft tissue (W 400, L 40)", 400, 40 },
             { "CT bone (W 1800, L 400)", 1800, 400 },
             { "CT lung (W 1500, L -600)", 1500, -600 },
             { "CT brain (W 80, L 40)", 80, 40 } } };
}

void qMeshStudioVolumeDisplay::applyPreset(const Preset& preset)
{
  this->Property->SetColorWindow(std::max(preset.window, 1e-6));
  this->Property->SetColorLevel(preset.level);
}
