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

#include "MeshSegLogicExport.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace meshseg {

struct OperationRecord
{
  using Point = std::array<double, 3>;
  std::string type; ///< "deform", "translate", "rotate", "scale", "smooth", "subdivide", "decimate", "interpolate"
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

/// Throws std::invalid_argument when a record cannot describe a valid operation on any mesh: an
/// unknown type, method or smoothing, a slice axis other than 0 to 2, a kernel, factor or
/// threshold out of range, a zero rotation axis, negative indices, non-finite numbers. What
/// depends on a mesh or a volume (a slice beyond it, a vertex it lacks) is checked where it is
/// applied.
MESHSEGLOGIC_EXPORT void ValidateOperation(const OperationRecord& record);

/// Every operation type a record can have.
MESHSEGLOGIC_EXPORT const std::vector<std::string>& OperationTypes();

MESHSEGLOGIC_EXPORT std::string OperationToJson(const OperationRecord& record);
/// Throws std::invalid_argument for text that is not an operation.
MESHSEGLOGIC_EXPORT OperationRecord OperationFromJson(const std::string& json);
/// A JSON array of operations (what stop_recording returns, dumped); throws std::invalid_argument.
MESHSEGLOGIC_EXPORT std::vector<OperationRecord> OperationsFromJson(const std::string& json);

/// "axial", "coronal" or "sagittal" for a slice normal (LPS), by its largest component.
MESHSEGLOGIC_EXPORT std::string SliceOrientationName(const std::array<double, 3>& normal);

} // namespace meshseg
