#pragma once
// A recorded user operation (sec. 4.15.2): what is needed to simulate it again on another volume
// of a 4D data set, plus a human label. Serialised as JSON for scripts and `meshseg replay`.
//
// Recorded for every operation: its type, the view (slice axis and index) it was made in, the
// press and release positions. Deformations add kernel size, attenuation, method and, when there
// is one, the gradient direction of the edge at the drop; transformations made from numbers add
// their numbers (vector, axis and angle, factor, centre).

#include "MeshSegLogicExport.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace meshseg {

struct OperationRecord
{
  using Point = std::array<double, 3>;
  std::string type;          ///< "deform", "translate", "rotate" or "scale"
  std::string label;         ///< e.g. "Deform (simple, k=20 mm) at axial slice 41"
  std::string meshID;        ///< the mesh node it changed
  int sliceAxis = -1;        ///< 0, 1, 2 (I, J, K); -1 when not made in a slice view
  int sliceIndex = -1;
  std::optional<Point> press, release;
  // Deformations
  std::string method;        ///< "simple" or "normals"
  std::string attenuation;   ///< "gauss" or "cubic"
  double kernelSize = 0.0;   ///< mm
  bool stickyEdges = false;
  bool autoSmooth = false;
  std::optional<Point> gradientDirection;
  // Transformations from numbers
  std::optional<Point> vector; ///< translation
  std::optional<Point> axis;   ///< rotation axis
  double angleDegrees = 0.0;
  double factor = 1.0;
  std::optional<Point> center;
};

MESHSEGLOGIC_EXPORT std::string OperationToJson(const OperationRecord& record);
/// Throws std::invalid_argument for text that is not an operation.
MESHSEGLOGIC_EXPORT OperationRecord OperationFromJson(const std::string& json);
/// A JSON array of operations (what stop_recording returns, dumped); throws std::invalid_argument.
MESHSEGLOGIC_EXPORT std::vector<OperationRecord> OperationsFromJson(const std::string& json);

/// "axial", "coronal" or "sagittal" for a slice normal (LPS), by its largest component.
MESHSEGLOGIC_EXPORT std::string SliceOrientationName(const std::array<double, 3>& normal);

} // namespace meshseg
