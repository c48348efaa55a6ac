#pragma once
// The 3D view of MeshStudio (sec. 5.2, area 6): the three slice planes of the displayed volume
// (each can be hidden), every visible mesh of the scene with its display node's colour and
// opacity, and optionally the mesh cut off above or below a plane (figure 5.2). Left drag
// rotates the camera, wheel zooms; modules add their own props (the deformation area).

#include "qMeshStudioModuleInterface.h"
#include "qMeshStudioRenderSurface.h"

#include <vtkSmartPointer.h>

#include <array>
#include <map>
#include <string>

class QWidget;
class qMeshStudioVolumeDisplay;
class vtkActor;
class vtkImageSlice;
class vtkImageSliceMapper;
class vtkMeshSegScene;
class vtkPlane;

class qMeshStudioThreeDViewWidget : public qMeshStudioView
{
  Q_OBJECT
public:
  explicit qMeshStudioThreeDViewWidget(QWidget* parent);
  ~qMeshStudioThreeDViewWidget() override;

  QWidget* widget() const;
  void setVolume(qMeshStudioVolumeDisplay* display);
  /// Show plane \p axis at slice \p index.
  void setSlice(int axis, int index);
  void setPlaneVisible(int axis, bool visible);
  /// Cut the meshes off on one side of plane \p axis (figure 5.2): side +1 keeps the part below
  /// the plane, -1 the part above, 0 shows everything.
  void setClipping(int axis, int side);
  int clippingAxis() const { return this->ClipAxis; }
  int clippingSide() const { return this->ClipSide; }
  /// Bring the mesh actors in line with the scene's mesh nodes (added, removed, display changed).
  void updateMeshes(vtkMeshSegScene* scene);
  /// Mesh points moved: refresh their polydata before the next render.
  void meshesModified();
  void resetCamera();

  QVTKOpenGLStereoWidget* renderWidget() const override { return this->Surface->widget(); }
  vtkRenderer* renderer() const override { return this->Surface->renderer(); }
  void renderNow() override { this->Surface->renderNow(); }
  void scheduleRender() override { this->Surface->scheduleRender(); }
  QPointF worldToDisplay(const double world[3]) const override { return this->Surface->worldToDisplay(world); }
  int renderCount() const { return this->Surface->renderCount(); }

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  void updateClipping();
  vtkMeshSegScene* Scene = nullptr;
  qMeshStudioRenderSurface* Surface;
  std::array<vtkSmartPointer<vtkImageSliceMapper>, 3> Mappers;
  std::array<vtkSmartPointer<vtkImageSlice>, 3> Slices;
  std::array<bool, 3> PlaneVisible{ { true, true, true } };
  std::map<std::string, vtkSmartPointer<vtkActor>> MeshActors; // by mesh node ID
  bool MeshesDirty = false;
  qMeshStudioVolumeDisplay* Display = nullptr;
  int ClipAxis = 2, ClipSide = 0;
  vtkSmartPointer<vtkPlane> ClipPlane;
};
