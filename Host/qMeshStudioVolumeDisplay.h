#pragma once
// A volume node as VTK renders it: the voxels as vtkImageData (sharing the volume's buffer, no
// copy) in index space scaled by the spacing, and the matrix that places it in the world
// (physical = origin + direction * (spacing .* index), LPS mm), with the intensity window the
// user chose for this volume (sec. 5.2, area 4: a window per volume of a 4D data set).

#include "MeshSegImageForward.h"
#include "vtkMRMLMeshSegVolumeNode.h"

#include <vtkImageData.h>
#include <vtkImageProperty.h>
#include <vtkMatrix4x4.h>
#include <vtkSmartPointer.h>

#include <QString>

#include <array>


class qMeshStudioVolumeDisplay
{
public:
  explicit qMeshStudioVolumeDisplay(vtkMRMLMeshSegVolumeNode* volume);
  ~qMeshStudioVolumeDisplay();

  vtkMRMLMeshSegVolumeNode* volume() const { return this->Volume; }
  vtkImageData* image() const { return this->Image; }
  /// Index space (scaled by the spacing) to world.
  vtkMatrix4x4* imageToWorld() const { return this->ImageToWorld; }
  /// Window and level, shared by every view that shows the volume.
  vtkImageProperty* property() const { return this->Property; }

  struct Preset
  {
    QString name;
    double window, level;
  };
  /// "Auto" (1st to 99th percentile), "Full range", and the usual CT windows.
  std::array<Preset, 6> presets() const;
  void applyPreset(const Preset& preset);
  double minimum() const { return this->Range[0]; }
  double maximum() const { return this->Range[1]; }

private:
  vtkSmartPointer<vtkMRMLMeshSegVolumeNode> Volume; // kept alive with the voxel buffer the image shares
  meshseg::FloatImage3Pointer Voxels;
  vtkSmartPointer<vtkImageData> Image;
  vtkSmartPointer<vtkMatrix4x4> ImageToWorld;
  vtkSmartPointer<vtkImageProperty> Property;
  double Range[2] = { 0, 1 };
  double Percentiles[2] = { 0, 1 };
};
