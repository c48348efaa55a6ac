#pragma once
// A recorded user operation (sec. 4.15.2): what is needed to simulate it again on another volume
// of a 4D data set, plus a human label. Serialised as JSON for scripts and `meshseg replay`.
//
// Recorded for every operation: its type, the view (slice axis and index) it was made in, the
// press and release positions. Deformations add kernel size, attenuation, method and, when there
// is one, the gradient direction of the edge at the drop; transformations made from numbers add
// their numbers (vector, axis and angle, factor, centre). Beyond sec. 4.15.2, the mesh
// optimisations are recorded too (smoothing, subdivision, decimation, interpolation, with their
// parameters), so that a replay does everything the user did.
//
// The operation table (MeshSegOperation.cxx) has one row per OperationKind: its name in JSON,
// its validation, the settings it carries in JSON, its propagation weighting and how it is
// replayed on an OperationTarget. A new operation is one row, one OperationTarget method and its
// algorithm.

#include "MeshSegLogicExport.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace meshseg {

/// What an operation does. The first eight and the outline deformation are recorded and replayed;
/// SetMesh, Propagate and TrackMesh change the meshes of several items of a 4D data set, and
/// MeshFromLabelmap and GrowFromClick replace a mesh by a labelmap's surface or by a region grown
/// in the image: they name their undo steps only.
enum class OperationKind
{
  Deform,
  Translate,
  Rotate,
  Scale,
  Smooth,
  Subdivide,
  Decimate,
  Interpolate,
  SetMesh,
  Propagate,
  TrackMesh,
  MeshFromLabelmap,
  GrowFromClick,
  DeformToOutline,
};

struct OperationRecord
{
  using Point = std::array<double, 3>;
  OperationKind kind = OperationKind::Deform;
  std::string label;         ///< e.g. "Deform (simple, k=20 mm) at axial slice 41"
  std::string meshID;        ///< the mesh node it changed
  int item = -1;             ///< the item of the 4D data set it was made on (-1: a 3D volume)
  int sliceAxis = -1;        ///< 0, 1, 2 (I, J, K); -1 when not made in a slice view
  int sliceIndex = -1;
  std::optional<Point> press, release;
  // Deformations
  std::string method;        ///< "simple" or "normals"
  std::string attenuation;   ///< "gauss" or "cubic"
  double kernelSize = 0.0;   ///< mm
  bool stickyEdges = false;
  bool autoSmooth = false;
  bool keepResolution = false;
  std::optional<Point> gradientDirection;
  // Outline deformations (MeshSegOutlineDeformation.h; slice, kernel and attenuation as above)
  std::vector<Point> outline; ///< the drawn points
  bool closed = true;         ///< a closed outline, or an open line that replaces part of the cut
  double strength = 1.0;      ///< the share of the outline's displacement (a propagation's weight)
  // Transformations from numbers
  std::optional<Point> vector; ///< translation
  std::optional<Point> axis;   ///< rotation axis
  double angleDegrees = 0.0;
  double factor = 1.0;
  std::optional<Point> center;
  // Optimisations
  std::string smoothing;      ///< smooth: "umbrella", "recursive_umbrella" or "barycentre"
  int iterations = 0;         ///< smooth
  std::vector<int> vertices;  ///< smooth: the vertex set (empty: all); interpolate: the sampling vertices
  std::vector<int> faces;     ///< subdivide: the marked faces (empty: the whole-mesh criterion)
  bool uniform = false;       ///< subdivide: one uniform step
  double threshold = 0.0;     ///< decimate
  int vertex = -1;            ///< interpolate
};

/// The kind's name in JSON ("deform", "translate", ..., "set_mesh", "propagate", "track_mesh",
/// "mesh_from_labelmap").
MESHSEGLOGIC_EXPORT const char* OperationName(OperationKind kind);
/// Throws std::invalid_argument for a name no kind has.
MESHSEGLOGIC_EXPORT OperationKind OperationKindFromName(const std::string& name);
/// Is the kind recorded, replayed and propagated (the first eight and the outline deformation)?
MESHSEGLOGIC_EXPORT bool IsReplayable(OperationKind kind);
/// Does the propagation weight scale it (sec. 4.14: a deformation, translation, rotation or
/// scaling)? Optimisations replay unweighted.
MESHSEGLOGIC_EXPORT bool IsMotion(OperationKind kind);

/// Throws std::invalid_argument when a record cannot describe a valid operation on any mesh: a
/// kind that is not replayable, an unknown method or smoothing, a slice axis other than 0 to 2, a kernel, factor or
/// threshold out of range, a zero rotation axis, negative indices, non-finite numbers. What
/// depends on a mesh or a volume (a slice beyond it, a vertex it lacks) is checked where it is
/// applied.
MESHSEGLOGIC_EXPORT void ValidateOperation(const OperationRecord& record);

/// The names of the replayable kinds, in the table's order.
MESHSEGLOGIC_EXPORT const std::vector<std::string>& OperationTypes();

/// The record scaled by w in [0, 1] (sec. 4.14): a translation, a rotation angle and a scale's
/// change (factor - 1), a deformation's vector and its kernel size, an outline's strength and its
/// kernel size; other kinds unchanged.
MESHSEGLOGIC_EXPORT OperationRecord WeightOperation(const OperationRecord& record, double weight);

/// What a recorded operation is replayed on: the facade's active mesh, or the mesh of a 4D item
/// in a propagation. Each returns the label of what it did.
class MESHSEGLOGIC_EXPORT OperationTarget
{
public:
  using Point = OperationRecord::Point;
  virtual ~OperationTarget() = default;
  /// The drag from press to release in slice (axis, index), with the record's settings (method,
  /// attenuation, kernel, Sticky Edges, smoothing, resolution) and its recorded centre.
  virtual std::string Deform(const OperationRecord& record) = 0;
  virtual std::string Translate(const Point& vector) = 0;
  virtual std::string Rotate(const Point& axis, double angleDegrees, const std::optional<Point>& centre) = 0;
  virtual std::string Scale(double factor, const std::optional<Point>& centre) = 0;
  virtual std::string Smooth(const std::string& method, int iterations, const std::vector<int>& vertices) = 0;
  virtual std::string Subdivide(const std::vector<int>& faces, bool uniform) = 0;
  virtual std::string Decimate(double threshold) = 0;
  virtual std::string Interpolate(int vertex, const std::vector<int>& samplingVertices) = 0;
  /// The outline in slice (axis, index) with the record's kernel, attenuation and strength.
  virtual std::string DeformToOutline(const OperationRecord& record) = 0;
};

/// Replays a record on a target through its kind's row; returns the label. Throws
/// std::invalid_argument for a kind that is not replayable.
MESHSEGLOGIC_EXPORT std::string ReplayOperation(const OperationRecord& record, OperationTarget& target);

MESHSEGLOGIC_EXPORT std::string OperationToJson(const OperationRecord& record);
/// Throws std::invalid_argument for text that is not an operation.
MESHSEGLOGIC_EXPORT OperationRecord OperationFromJson(const std::string& json);
/// A JSON array of operations (what stop_recording returns, dumped); throws std::invalid_argument.
MESHSEGLOGIC_EXPORT std::vector<OperationRecord> OperationsFromJson(const std::string& json);

/// "axial", "coronal" or "sagittal" for a slice normal (LPS), by its largest component.
MESHSEGLOGIC_EXPORT std::string SliceOrientationName(const std::array<double, 3>& normal);

} // namespace meshseg
