#pragma once
// Slice-cut editing in one slice view (sec. 5.4.3, figures 5.9, 5.10, 4.10): the view shows the
// mesh's cut with the current slice in pink and the cuts two slices above and below in green;
// in a deformation mode a click on or near the cut sets the deformation centre and colours the
// deformation area's part of the cut yellow, shift+wheel changes the kernel size (the area
// follows), and a right drag deforms (the vector from the centre to the mouse), redrawing this
// view on every mouse move; the release runs what the logic runs after a drop. In a transform
// mode a right drag translates, rotates or scales the mesh (sec. 5.4.2). Optionally the edge
// voxels of the slice are overlaid, coloured by class.
//
// Beyond the thesis: in a deformation mode a left drag draws an outline (shown in yellow while it
// is drawn); at the release the mesh's cut follows it (vtkSlicerMeshSegmentationLogic::
// DeformToOutline, the automatic kernel), closed when the line ends near where it began, else
// the part of the cut between its ends. A left press without a drag stays the click that sets
// the centre. Shift+left clicks lay an outline point by point instead, Enter ends it. When growing is on (qMeshSegEditSettings::isGrowing) a left click asks for a start
// grown from the image there.
//
// Every other segment (every other mesh of the scene shown in the slices, but the other time points'
// or modalities' own meshes) is drawn with its cut in its own colour, thinner than the edited one.
//
// The editor knows the view only through qMeshSegSliceViewHooks (Widgets do not know the host).
// The overlays lie on the slice plane, nudged towards the camera so that the image never hides them.

#include "MeshSegWidgetsExport.h"

#include <vtkSmartPointer.h>

#include <QObject>
#include <QPoint>
#include <QString>

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

class QTimer;
class QWidget;
class qMeshSegEditSettings;
class vtkActor;
class vtkMRMLMeshNode;
class vtkMRMLMeshSegVolumeNode;
class vtkRenderer;
class vtkSlicerMeshSegmentationLogic;

/// How the editor reaches its slice view.
struct qMeshSegSliceViewHooks
{
  QWidget* eventWidget = nullptr; ///< receives the mouse, wheel and key events
  vtkRenderer* renderer = nullptr;
  std::function<int()> axis;
  std::function<int()> sliceIndex;
  std::function<bool(const QPoint& pixel, double world[3])> displayToSlice;
  std::function<void()> renderNow;
};

class MESHSEGWIDGETS_EXPORT qMeshSegSliceCutEditor : public QObject
{
  Q_OBJECT
public:
  /// Colours of the overlays (RGB in [0, 1]); tests look for them in screenshots.
  static constexpr double CurrentCutColour[3] = { 1.0, 0.3, 0.75 }; ///< pink
  static constexpr double NeighbourCutColour[3] = { 0.2, 0.95, 0.3 }; ///< green
  static constexpr double AreaColour[3] = { 1.0, 1.0, 0.0 };        ///< yellow
  static constexpr double EdgeColour[3] = { 0.0, 0.8, 1.0 };        ///< cyan: edge voxels (one colour)
  static constexpr double GuardColour[3] = { 1.0, 0.55, 0.0 };      ///< orange: where a scaled-back drop stopped
  /// The cuts shown on each side of the current slice (figure 5.9: two above, two below).
  static constexpr int NeighbourSlices = 2;
  /// A left drag shorter than this (voxels) is a click, not an outline.
  static constexpr double OutlineMinimumVoxels = 3.0;

  qMeshSegSliceCutEditor(vtkSlicerMeshSegmentationLogic* logic, qMeshSegEditSettings* settings,
                         qMeshSegSliceViewHooks hooks, QObject* parent = nullptr);
  ~qMeshSegSliceCutEditor() override;

  /// Recompute the overlays from the logic's active mesh now (no render).
  void refresh();
  /// Refresh and render soon: coalesced, at most 10 per second, never a backlog.
  void scheduleFollow();
  /// Off while a long task runs (the mesh may be changing on its thread): events go to the host.
  void setEnabled(bool enabled);
  void setEdgeOverlay(bool visible, bool byClass);
  bool isDragging() const { return this->Dragging || this->Transforming; }
  /// The deformation area shown (the clicked centre's preview, or the live drag's area).
  const std::vector<int>& areaVertices() const { return this->Area; }
  /// The mark of the last drop the self-intersection guard scaled back (until the next press).
  bool isGuardMarkShown() const;
  int axis() const { return this->Hooks.axis(); }

signals:
  /// A drag or transformation moved the mesh (the other views follow).
  void meshMoved();
  /// An operation ended with one undo step (\p label), or was cancelled (empty label).
  void operationFinished(const QString& label);
  void areaChanged(const std::vector<int>& vertices);
  void sphereRequested(double x, double y, double z);
  void growRequested(double x, double y, double z);
  /// The self-intersection guard kept only \p scaledTo of the drag (< 1); the view shows where.
  void guardScaledBack(double scaledTo);
  void message(const QString& text, bool error);

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  using Vec3Array = std::array<double, 3>;
  bool pressDeformation(const QPoint& pixel, bool right);
  void updatePreview();
  void drawCuts(vtkMRMLMeshNode* mesh, vtkMRMLMeshSegVolumeNode* volume, int axis, int index);
  /// The cuts of the other segments than \p edited, each in its colour, on this view's slice.
  void drawSegmentCuts(const vtkMRMLMeshNode* edited, vtkMRMLMeshSegVolumeNode* volume, int axis, int index);
  /// The area shown, its vertex mask, and areaChanged.
  void setArea(std::vector<int> area);
  void updateEdgeOverlay();
  void finishDrag();
  /// The outline drawn with the left button: the cut follows it, or it was a click.
  void finishOutline();
  void showOutline();
  /// The orange mark from where the scaled-back drop stopped to where the user dropped.
  void showGuardMark(const Vec3Array& stopped, const Vec3Array& dropped);
  void hideGuardMark();
  void cancelAll();

  vtkSlicerMeshSegmentationLogic* Logic;
  qMeshSegEditSettings* Settings;
  qMeshSegSliceViewHooks Hooks;
  QTimer* FollowTimer;
  vtkSmartPointer<vtkActor> CurrentCut, NeighbourCuts, AreaCut, CentreMark, Edges, GuardMark, SegmentCuts, OutlineMark;
  /// The other segments' cutters, kept while their mesh and the slice axis stay the same.
  struct SegmentCutter;
  std::vector<std::unique_ptr<SegmentCutter>> SegmentCutters;
  /// What the segment cuts were drawn from (slice, edited mesh, every mesh's points version and
  /// display time): a refresh where none changed (every mouse move of a drag) draws them not again.
  std::vector<unsigned long> SegmentCutsDrawnFrom;
  Vec3Array DragCentre{}, LastDrop{};
  std::vector<int> Area;
  std::vector<char> AreaMask; // per mesh vertex: in the area
  bool Enabled = true;
  bool Dragging = false;
  bool Transforming = false;
  /// The outline being drawn (left button held in a deformation mode), or laid by shift+clicks
  /// until Enter, on the slice.
  bool DrawingOutline = false;
  bool ClickingOutline = false;
  std::vector<Vec3Array> Outline;
  QString PressMessage; // why the left press set no centre, said if it stays a click
  bool ShowEdges = false, EdgesByClass = false;
  int EdgesShownFor = -1;       // slice index of the edge overlay
  const void* EdgesOf = nullptr; // edge map node of the overlay
  unsigned long EdgesVersion = 0;
};
