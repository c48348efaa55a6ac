#pragma once
// The module's logic facade: applies the thesis' operations to the scene's nodes, records them
// (sec. 4.15.2) and owns undo/redo. Every mutating call is one labelled undo step and goes
// through one commit path (meshseg::EditSession::Commit): check the arguments, compute with the
// before-state kept (meshseg::MeshTransaction), verify the result (finite; closed and manifold
// where it was; no new self-intersection: the guard scales a change back until there is none),
// then commit the mesh, the undo step, the recording and one event together. An exception at any
// stage (thrown as std::invalid_argument / std::out_of_range for bad arguments, std::logic_error
// for a wrong state, std::runtime_error for a result that fails the checks) leaves the mesh, the
// history and the recording as they were. A live drag is an operation in progress: it locks its mesh node,
// so that other edits of it are refused until the drag ends or is cancelled.
//
// The active mesh is edited on the active volume: slice (axis, index) is the plane through the
// voxel centres of that slice, its normal the volume's direction along the axis.

#include "MeshSegDecimation.h"
#include "MeshSegDeformation.h"
#include "MeshSegEdgeDetection.h"
#include "MeshSegLabelmapSurface.h"
#include "MeshSegLogicExport.h"
#include "MeshSegMotionTracking.h"
#include "MeshSegOperation.h"
#include "MeshSegRegionGrowing.h"
#include "MeshSegSmoothing.h"
#include "MeshSegUndoHistory.h"

#include <vtkObject.h>

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

class vtkMeshSegScene;
class vtkMRMLEdgeMapNode;
class vtkMRMLMeshNode;
class vtkMRMLMeshSegVolumeNode;
class vtkMRMLVolumeSequenceNode;

class MESHSEGLOGIC_EXPORT vtkSlicerMeshSegmentationLogic : public vtkObject
{
public:
  using Vec3 = meshseg::Vec3;
  static vtkSlicerMeshSegmentationLogic* New();
  vtkTypeMacro(vtkSlicerMeshSegmentationLogic, vtkObject);

  void SetScene(vtkMeshSegScene* scene);
  vtkMeshSegScene* GetScene() const;

  /// Edit mesh on a volume. Both must be in the scene.
  void SetActive(vtkMRMLMeshNode* mesh, vtkMRMLMeshSegVolumeNode* volume);
  /// Edit mesh on item \p item of a sequence: the mesh becomes that item's mesh, and the items
  /// that have none get a copy (sec. 4.15.1).
  void SetActive(vtkMRMLMeshNode* mesh, vtkMRMLVolumeSequenceNode* sequence, int item);
  /// A volume on display that has no mesh yet (a bare start): the volume becomes active, the
  /// mesh and the sequence none, so that a start mesh can be placed on it. Throws as SetActive.
  void SetActiveVolume(vtkMRMLMeshSegVolumeNode* volume);
  vtkMRMLMeshNode* GetActiveMesh() const;
  vtkMRMLMeshSegVolumeNode* GetActiveVolume() const;
  /// The sequence and item of the last SetActive(mesh, sequence, item); nullptr and -1 after
  /// SetActive(mesh, volume).
  vtkMRMLVolumeSequenceNode* GetActiveSequence() const;
  int GetActiveItem() const;

  /// 4D (sec. 4.14, 4.15): the mesh of an item of the active sequence (nullptr when it has none).
  /// Throws std::logic_error without an active sequence, std::out_of_range for a bad item.
  vtkMRMLMeshNode* MeshOf(int item) const;
  /// Set Mesh (alg. 4.16): the active item's mesh copied into the given items' meshes, one undo
  /// step. Throws before anything changes for a bad or repeated item, the active item itself, an
  /// item without a mesh or one in use.
  std::string SetMeshTo(const std::vector<int>& items);
  struct PropagationResult
  {
    std::string label;
    std::vector<int> items;      ///< the targets, in order
    std::vector<int> applied;    ///< operations applied, per target
    std::vector<int> skipped;    ///< operations left out, per target (weight, slice missed, ...)
    std::vector<std::string> skippedWhy;
    double seconds = 0.0;
  };
  /// Propagation (alg. 4.17, 4.19; MeshSegPropagation.h): replay \p operations (recorded on
  /// their item, or on the active item) on every target item (default: every other item), each
  /// scaled by the Gaussian over the item distance when \p weighted (sigma in items; default a
  /// third of the number of items). One task per target on \p threads threads (0: the machine's
  /// cores); the result does not depend on the thread count. One undo step for all targets. The
  /// stage callback hears "propagation" every 20 ms on the calling thread: a Cancel thrown from it
  /// stops every task and leaves every target as it was.
  PropagationResult Propagate(const std::vector<meshseg::OperationRecord>& operations,
                              const std::vector<int>& targets = {}, bool weighted = true,
                              std::optional<double> sigma = std::nullopt, int threads = 0);

  struct TrackingResult
  {
    std::string label;
    std::vector<int> items;          ///< the targets, in order
    std::vector<double> largestMove; ///< mm: the longest vertex displacement, per target
    std::vector<double> scaledTo;    ///< the share of the motion the guard kept, per target (1: all)
    double seconds = 0.0;
  };
  /// Track Mesh (MeshSegMotionTracking.h; beyond the thesis): the active item's mesh carried to
  /// every target item (default: every other item) along the image motion from the active item
  /// to that one, instead of copied. Time series only (the items of a 3D+M set show different
  /// contrasts and do not move). Each target's result is guarded: where the carried mesh would
  /// intersect itself more than the active one, the motion is scaled back (bisection). Tasks,
  /// threads, Cancel ("tracking" every 20 ms) and the one undo step as Propagate.
  TrackingResult TrackMesh(const std::vector<int>& targets = {},
                           const meshseg::MotionTrackingSettings& settings = {}, int threads = 0);

  /// The 2D cut of the active mesh with slice (axis, index) of the active volume (sec. 4.6).
  meshseg::SliceCut CutSlice(int axis, int index);

  /// A drag in a slice view (sec. 5.4.3): the cut point nearest to press becomes the deformation
  /// centre; it must lie within the pick tolerance max(k, 2 in-plane voxels). Press and release
  /// are projected onto the slice plane. Each UpdateDrag recomputes from the mesh as it was at the
  /// press; EndDrag commits one operation and returns its label.
  struct DeformResult
  {
    int moved = 0;
    std::string label;
    Vec3 centre;                  ///< the deformation centre at the press
    int snapped = 0;              ///< vertices Sticky Edges moved onto an edge
    int smoothingPasses = 0;      ///< automatic smoothing passes (sec. 4.15.1)
    bool edgesRecomputed = false; ///< the mesh outgrew the edge box (sec. 4.15.1)
    bool selfIntersectionsPrevented = false; ///< the guard scaled a stage of the drop back
    double scaledTo = 1.0;        ///< the fraction of the drag vector kept by the guard
    int refinementSplits = 0;     ///< edges the resolution keeping split (MeshSegAreaRefinement.h)
    double kernelSize = 0.0;      ///< k, mm: the settings' or the automatic one
  };
  /// With settings.stickyEdges, EndDrag runs Sticky Edges (computing the edges first when the
  /// volume has none yet); with settings.autoSmooth it then smooths the area's vertices whose
  /// curvature exceeds the threshold (sec. 4.15.1). Both belong to the same undo step.
  void BeginDrag(int axis, int index, const Vec3& press, const meshseg::DeformationSettings& settings);
  int UpdateDrag(const Vec3& release);
  DeformResult EndDrag();
  void CancelDrag();
  bool IsDragging() const;
  /// The current drag's deformation area (vertex indices), for highlighting it.
  const std::vector<int>& GetDragArea() const;

  /// The deformation centre and area a press would give, changing nothing (sec. 5.4.3: a click on
  /// or near the cut shows the area before the drag). Throws as BeginDrag does for a press that
  /// is too far from the cut.
  struct AreaPreview
  {
    Vec3 centre;
    std::vector<int> vertices;
  };
  AreaPreview PreviewDragArea(int axis, int index, const Vec3& press, const meshseg::DeformationSettings& settings);

  /// The kernel size the tool proposes for a drag of the active mesh (MeshSegKernelSize.h: it
  /// follows the mesh's size, and the drag's length when known). Throws std::logic_error without
  /// an active mesh, std::invalid_argument for a mesh that encloses no volume.
  double AutoKernelSize(std::optional<double> dragLength = std::nullopt) const;
  /// One-shot deformation: BeginDrag, UpdateDrag(release), EndDrag.
  DeformResult Deform(int axis, int index, const Vec3& press, const Vec3& release,
                      const meshseg::DeformationSettings& settings);

  /// An outline drawn on slice (axis, index) (MeshSegOutlineDeformation.h, beyond the thesis): the
  /// mesh's cut there follows the drawn points (closed: the whole loop nearest to them; open: the
  /// part of it between the line's ends), the surface around it following with the kernel's
  /// falloff (\p kernelSize mm; none: AutoOutlineKernelSize for the largest move). One undo step through
  /// the commit path (the moved vertices guarded), recorded and propagated as a drag is (the
  /// propagation's weight scales the displacement and the kernel). Throws, changing nothing, for
  /// fewer than 2 points (3 closed), points that are not finite, a slice the mesh does not cross.
  /// \p strength in [0, 1]: the share of the displacement (a weighted replay's).
  struct OutlineResult
  {
    std::string label;            ///< empty when nothing moved
    int moved = 0;
    int matched = 0;              ///< cut points that follow the line
    int constrained = 0;          ///< vertices held by the cut
    double kernelSize = 0.0;      ///< mm, the one given or the automatic one
    double largestMove = 0.0;     ///< mm, of a cut point
    bool selfIntersectionsPrevented = false;
    double scaledTo = 1.0;
    bool edgesRecomputed = false;
  };
  OutlineResult DeformToOutline(int axis, int index, const std::vector<Vec3>& points, bool closed = true,
                                std::optional<double> kernelSize = std::nullopt,
                                meshseg::Attenuation attenuation = meshseg::Attenuation::Gauss, double strength = 1.0);
  /// Transformations of the whole active mesh (sec. 4.7); the centre defaults to the mesh's.
  std::string Translate(const Vec3& vector);
  std::string Rotate(const Vec3& axis, double angleDegrees, const std::optional<Vec3>& centre = std::nullopt);
  std::string Scale(double factor, const std::optional<Vec3>& centre = std::nullopt);
  /// A transformation from a mouse drag (sec. 5.4.2): mode "translate", "rotate" or "scale",
  /// press and current positions; viewNormal is the axis for a rotation whose vectors are parallel.
  std::string TransformFromMouse(const std::string& mode, const Vec3& press, const Vec3& current,
                                 const Vec3& viewNormal = Vec3(0, 0, 1));

  /// A live transformation from a mouse drag (sec. 5.4.2: the mesh transforms with the mouse
  /// motion; the release ends the step): the mesh is locked meanwhile and every update is computed
  /// from the press state. EndTransform commits exactly TransformFromMouse(mode, press, last
  /// position, viewNormal), one undo step, and returns its label ("" when the mouse did not move).
  void BeginTransform(const std::string& mode, const Vec3& press, const Vec3& viewNormal = Vec3(0, 0, 1));
  void UpdateTransform(const Vec3& current);
  std::string EndTransform();
  void CancelTransform();
  bool IsTransforming() const;

  /// Mesh optimisation (sec. 4.9 to 4.12, 4.15.3, 5.4.5); each is one undo step on the active
  /// mesh and returns its label. Arguments are checked before anything changes.
  struct OptimisationResult
  {
    std::string label;
    size_t verticesBefore = 0, verticesAfter = 0, facesBefore = 0, facesAfter = 0;
    int moved = 0;  ///< vertices that moved (smoothing, interpolation)
    int steps = 0;  ///< subdivision steps or decimation rounds
    bool selfIntersectionsPrevented = false; ///< the guard scaled the change back
    double scaledTo = 1.0;
  };
  /// Smooth the given vertices, or the whole mesh when empty (sec. 4.12).
  OptimisationResult Smooth(meshseg::SmoothingMethod method, int iterations, const std::vector<int>& vertices = {});
  /// Adaptive sqrt(3) subdivision of the marked faces (sec. 4.10.2, feature edges kept), or with
  /// no faces the whole-mesh criterion of sec. 4.15.3; with uniform, one step of sec. 4.10.1.
  OptimisationResult Subdivide(const std::vector<int>& faces = {}, bool uniform = false);
  /// Decimation after Hussain et al. (sec. 4.11).
  OptimisationResult Decimate(double threshold = meshseg::DefaultDecimationThreshold);
  /// Interpolation between slices (sec. 4.9).
  OptimisationResult Interpolate(int vertex, const std::vector<int>& samplingVertices);

  /// The active mesh replaced by the surface of \p label in \p labelmap (MeshSegLabelmapSurface.h:
  /// a valid segmentation in the labelmap's physical space), as one undo step; returns its label.
  /// Throws, changing nothing, for a missing labelmap or label and what LabelmapToMesh throws.
  std::string SetMeshFromLabelmap(vtkMRMLMeshSegVolumeNode* labelmap, double label,
                                  const meshseg::LabelmapSurfaceSettings& settings = {});

  /// A start grown from one click (MeshSegRegionGrowing.h, beyond the thesis): the region of the
  /// active volume connected to \p point whose intensities are like the click's, within a box of
  /// \p radius mm (none: 10, 20, 40 mm until the region stays inside), turned into a valid mesh
  /// as a labelmap is (LabelmapToMesh). With an active mesh, that mesh is replaced, one undo step
  /// ("Grow from click ..."); in a bare start (SetActiveVolume) a new mesh node "Grown" is added
  /// and made active, as placing a start sphere adds one. Returns the mesh node. Throws, changing
  /// nothing: std::logic_error without an active volume or during a drag, std::invalid_argument
  /// for a point outside the volume or a bad radius, std::runtime_error when the region leaks past
  /// its box (the message says so and what to do).
  /// \p method: confidence-connected growing (the default) or a geodesic active contour.
  vtkMRMLMeshNode* GrowFromClick(const Vec3& point, std::optional<double> radius = std::nullopt,
                                 meshseg::GrowingMethod method = meshseg::GrowingMethod::ConfidenceConnected);
  struct EdgeResult
  {
    size_t edgeVoxels = 0;
    uint32_t classes = 0;
    std::array<int64_t, 6> box{};
    double seconds = 0.0;
    std::string method; ///< what "auto" chose
  };
  /// Detect and classify the edges of the active volume in the box around the active mesh
  /// (sec. 4.3 to 4.5) into the volume's edge map node (created when it has none). The settings
  /// are kept for later automatic recomputes. Not an undo step: edges are derived data. The stage
  /// callback hears "edge detection" before every slab and "edge classification"; a Cancel
  /// thrown from it leaves the scene unchanged.
  EdgeResult DetectEdges(const meshseg::EdgeDetectionSettings& settings);
  /// The edge map of the active volume, or nullptr.
  vtkMRMLEdgeMapNode* GetEdgeMap() const;
  /// The settings of the edge detections the logic starts by itself (the first Sticky Edges drop,
  /// the recompute criteria of sec. 4.15.1); DetectEdges keeps its settings here too.
  void SetEdgeDetectionSettings(const meshseg::EdgeDetectionSettings& settings);
  const meshseg::EdgeDetectionSettings& GetEdgeDetectionSettings() const;
  /// Would the next Sticky Edges drop need an edge detection first: no edge map for the active
  /// volume yet, or the mesh outgrew the box its edges were found in (sec. 4.15.1)?
  bool EdgesNeedUpdate() const;
  /// Detect the edges with the kept settings when EdgesNeedUpdate; returns whether it did. A mesh
  /// outside the volume has none to find (false); other errors throw as DetectEdges does.
  bool UpdateEdges();
  /// Do the drops and the operations bring the edges up to date themselves (the default: scripts
  /// and batch runs), or does the caller run UpdateEdges, e.g. a GUI on a worker thread so that no
  /// drop waits for an edge detection?
  void SetUpdatesEdgesItself(bool itself);

  /// Apply a recorded operation to the active mesh (batch replay, and the simulation of a user's
  /// step on another volume, sec. 4.14): a deformation is the same drag from press to release in
  /// the same slice; a transformation uses its recorded numbers. One undo step; returns its label.
  std::string ApplyRecorded(const meshseg::OperationRecord& record);

  void Undo();
  void Redo();
  bool CanUndo() const;
  bool CanRedo() const;
  std::vector<std::string> GetHistoryLabels() const;
  std::vector<std::string> GetRedoLabels() const;
  meshseg::UndoHistory& GetUndoHistory();

  /// The self-intersection guard (on by default): after every operation the changed triangles
  /// are tested against the rest, and a position change is scaled back until none intersect.
  void SetSelfIntersectionGuard(bool on);
  bool GetSelfIntersectionGuard() const;

  /// Called with a stage's name before it runs, for progress reports: the operation's name
  /// (OperationName: "translate", "smooth", "subdivide", ...), "refinement", "edge detection",
  /// "edge classification", "sticky edges", "smoothing", "guard", "verify", and "propagation" or
  /// "tracking" every 20 ms while a 4D operation's tasks run. An exception thrown from it
  /// (a Cancel) aborts the operation, which then changes nothing.
  void SetStageCallback(std::function<void(const std::string& stage)> callback);

  /// Record the operations from now on (sec. 4.15.2, "Prop. Start").
  void StartRecording();
  /// Stop recording and return what was recorded ("Prop. End").
  std::vector<meshseg::OperationRecord> StopRecording();
  bool IsRecording() const;

protected:
  vtkSlicerMeshSegmentationLogic();
  ~vtkSlicerMeshSegmentationLogic() override;

private:
  /// The working objects and state: the active nodes, the slice cutters, the drag and the
  /// transformation in progress, the edit session (commit path, undo, recording, versions), the
  /// algorithms' reusable finders (vtkSlicerMeshSegmentationLogicInternal.h).
  struct vtkInternal;
  std::unique_ptr<vtkInternal> Internal;

  vtkSlicerMeshSegmentationLogic(const vtkSlicerMeshSegmentationLogic&) = delete;
  void operator=(const vtkSlicerMeshSegmentationLogic&) = delete;
};
