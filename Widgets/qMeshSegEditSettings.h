#pragma once
// What the user chose for editing in the Mesh Segmentation panel (figure 5.6, area 2) and in the
// views: the kernel size (by default it follows the mesh's size, MeshSegKernelSize.h, until the
// user sets one), the mode (a transformation or a deformation method), the attenuation,
// Sticky Edges, the deformation centre clicked in a slice view, and the marked triangles and
// interpolation vertex (sec. 5.4.5). Shared by the panel's areas and the view editors, so that the
// kernel slider and shift+wheel in a slice view are one value.

#include "MeshSegWidgetsExport.h"

#include "MeshSegAttenuation.h"
#include "MeshSegDeformation.h"

#include <QObject>

#include <array>
#include <optional>
#include <set>

class MESHSEGWIDGETS_EXPORT qMeshSegEditSettings : public QObject
{
  Q_OBJECT
public:
  enum class Mode
  {
    Navigate, ///< the views only navigate
    Translate,
    Rotate,
    Scale,
    SimpleDeformation,  ///< sec. 4.7.1
    NormalsDeformation, ///< sec. 4.7.2
  };
  static constexpr double MinimumKernelSize = 0.5, MaximumKernelSize = 200.0; ///< mm

  using QObject::QObject;

  Mode mode() const { return this->CurrentMode; }
  bool isDeformationMode() const { return this->CurrentMode == Mode::SimpleDeformation || this->CurrentMode == Mode::NormalsDeformation; }
  bool isTransformMode() const { return this->CurrentMode == Mode::Translate || this->CurrentMode == Mode::Rotate || this->CurrentMode == Mode::Scale; }
  /// "translate", "rotate" or "scale" for a transform mode.
  const char* transformName() const;
  double kernelSize() const { return this->KernelSize; }
  meshseg::Attenuation attenuation() const { return this->AttenuationFunction; }
  bool stickyEdges() const { return this->Sticky; }
  bool autoSmooth() const { return this->AutoSmooth; }
  /// The settings of a drag in the current mode.
  meshseg::DeformationSettings deformationSettings() const;

  /// The deformation centre clicked in a slice view (sec. 5.4.3), if any.
  struct Centre
  {
    int axis, index;
    std::array<double, 3> position;
  };
  const std::optional<Centre>& centre() const { return this->Clicked; }

  /// The next left click in a slice view places a start sphere there (figure 5.6, area 1).
  bool isPlacingSphere() const { return this->PlacingSphere; }
  /// The next left click in a slice view grows a start from the image there (beyond the thesis;
  /// vtkSlicerMeshSegmentationLogic::GrowFromClick). Placing a sphere and growing exclude each other.
  bool isGrowing() const { return this->Growing; }
  /// Does the kernel follow the mesh's size (the panel's Auto, on by default)?
  bool kernelFollowsMesh() const { return this->KernelFollows; }

  const std::set<int>& markedFaces() const { return this->Marked; }
  int interpolationVertex() const { return this->InterpolationVertex; }

public slots:
  void setMode(Mode mode);
  /// The user's kernel, clamped to [MinimumKernelSize, MaximumKernelSize]: it no longer follows the mesh.
  void setKernelSize(double millimetres);
  /// The kernel that follows the mesh's size, taken only while kernelFollowsMesh(), to 0.1 mm.
  void setAutomaticKernelSize(double millimetres);
  void setKernelFollowsMesh(bool on);
  void setGrowing(bool on);
  void setAttenuation(meshseg::Attenuation attenuation);
  void setStickyEdges(bool on);
  void setAutoSmooth(bool on);
  void setCentre(int axis, int index, const std::array<double, 3>& position);
  void clearCentre();
  void setPlacingSphere(bool on);
  /// Figure 5.12: a click marks a triangle or removes its mark; with \p add (shift) the others stay.
  void toggleFace(int face, bool add);
  void setInterpolationVertex(int vertex);
  /// Marks no longer apply after a topology change.
  void clearMarks();

signals:
  void modeChanged(Mode mode);
  void kernelSizeChanged(double millimetres);
  void deformationOptionsChanged();
  void centreChanged();
  void marksChanged();
  void placingSphereChanged(bool on);
  void growingChanged(bool on);
  void kernelFollowsMeshChanged(bool on);

private:
  Mode CurrentMode = Mode::Navigate;
  double KernelSize = 10.0;
  meshseg::Attenuation AttenuationFunction = meshseg::Attenuation::Gauss;
  bool Sticky = true;
  bool AutoSmooth = true;
  std::optional<Centre> Clicked;
  bool PlacingSphere = false;
  bool Growing = false;
  bool KernelFollows = true;
  std::set<int> Marked;
  int InterpolationVertex = -1;
};
