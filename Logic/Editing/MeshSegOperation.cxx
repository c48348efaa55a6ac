#include "MeshSegOperation.h"

#include "MeshSegSmoothing.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <climits>
#include <cmath>
#include <stdexcept>

namespace meshseg {

namespace {

using Json = nlohmann::json;

void PutPoint(Json& json, const char* key, const std::optional<OperationRecord::Point>& point)
{
  if (point)
    json[key] = *point;
}

void GetPoint(const Json& json, const char* key, std::optional<OperationRecord::Point>& point)
{
  if (json.contains(key))
    point = json.at(key).get<OperationRecord::Point>();
}

/// Operations nest three levels deep (list, operation, point); a deeper text is refused while it
/// is parsed, before it can exhaust the stack. Numbers must be finite (1e999 parses as infinity).
constexpr int MaximumDepth = 16;

Json ParseBounded(const std::string& text)
{
  return Json::parse(text, [](int depth, Json::parse_event_t event, Json& parsed) {
    if (depth > MaximumDepth)
      throw std::invalid_argument("nested more than " + std::to_string(MaximumDepth) + " levels deep");
    if (event == Json::parse_event_t::value && parsed.is_number_float() && !std::isfinite(parsed.get<double>()))
      throw std::invalid_argument("a number is not finite");
    return true;
  });
}

/// An integer field: a JSON integer within int's range (a float such as 1e15 converted to int
/// would be undefined behaviour).
int ToInt(const Json& value, const char* key)
{
  if (!value.is_number_integer())
    throw std::invalid_argument(std::string("'") + key + "' must be an integer");
  const auto wide = value.get<long long>();
  if (value.is_number_unsigned() ? value.get<unsigned long long>() > static_cast<unsigned long long>(INT_MAX)
                                 : (wide < INT_MIN || wide > INT_MAX))
    throw std::invalid_argument(std::string("'") + key + "' is out of range");
  return static_cast<int>(wide);
}

int IntValue(const Json& json, const char* key, int fallback)
{
  return json.contains(key) ? ToInt(json.at(key), key) : fallback;
}

std::vector<int> IntList(const Json& json, const char* key)
{
  std::vector<int> values;
  if (!json.contains(key))
    return values;
  if (!json.at(key).is_array())
    throw std::invalid_argument(std::string("'") + key + "' must be a list of integers");
  for (const Json& value : json.at(key))
    values.push_back(ToInt(value, key));
  return values;
}

OperationRecord RecordFromJson(const Json& json)
{
  try
  {
    if (!json.is_object())
      throw std::invalid_argument("expected a JSON object");
    OperationRecord r;
    r.kind = OperationKindFromName(json.at("type").get<std::string>());
    r.label = json.value("label", "");
    r.meshID = json.value("mesh", "");
    r.item = IntValue(json, "item", -1);
    r.sliceAxis = IntValue(json, "slice_axis", -1);
    r.sliceIndex = IntValue(json, "slice_index", -1);
    GetPoint(json, "press", r.press);
    GetPoint(json, "release", r.release);
    r.method = json.value("method", "");
    r.attenuation = json.value("attenuation", "");
    r.kernelSize = json.value("kernel_size", 0.0);
    r.stickyEdges = json.value("sticky_edges", false);
    r.autoSmooth = json.value("auto_smooth", false);
    r.keepResolution = json.value("keep_resolution", false);
    GetPoint(json, "gradient_direction", r.gradientDirection);
    GetPoint(json, "vector", r.vector);
    GetPoint(json, "axis", r.axis);
    r.angleDegrees = json.value("angle_degrees", 0.0);
    r.factor = json.value("factor", 1.0);
    GetPoint(json, "center", r.center);
    r.smoothing = json.value("smoothing", "");
    r.iterations = IntValue(json, "iterations", 0);
    r.vertices = IntList(json, "vertices");
    r.faces = IntList(json, "faces");
    r.uniform = json.value("uniform", false);
    r.threshold = json.value("threshold", 0.0);
    r.vertex = IntValue(json, "vertex", -1);
    if (json.contains("outline"))
      r.outline = json.at("outline").get<std::vector<OperationRecord::Point>>();
    r.closed = json.value("closed", true);
    r.strength = json.value("strength", 1.0);
    ValidateOperation(r);
    return r;
  }
  catch (const Json::exception& error)
  {
    throw std::invalid_argument(std::string("Not a recorded operation: ") + error.what());
  }
}

bool Finite(const std::optional<OperationRecord::Point>& p)
{
  return !p || std::all_of(p->begin(), p->end(), [](double v) { return std::isfinite(v); });
}

OperationRecord::Point Scaled(const OperationRecord::Point& p, double w) { return { w * p[0], w * p[1], w * p[2] }; }

// The rows' parts, one function per kind and part.

/// A drag's or an outline's slice, kernel and attenuation.
void ValidateSliceEdit(const OperationRecord& r, const char* what)
{
  if (r.sliceAxis < 0 || r.sliceAxis > 2 || r.sliceIndex < 0)
    throw std::invalid_argument(std::string(what) + " needs slice_axis 0, 1 or 2 and a slice_index >= 0");
  if (!(r.kernelSize > 0.0))
    throw std::invalid_argument("the kernel size must be positive");
  if (r.attenuation != "gauss" && r.attenuation != "cubic")
    throw std::invalid_argument("unknown attenuation '" + r.attenuation + "' (gauss or cubic)");
}

void ValidateDeform(const OperationRecord& r)
{
  ValidateSliceEdit(r, "a deformation");
  if (!r.press || !r.release)
    throw std::invalid_argument("a deformation needs its press and release positions");
  if (r.method != "simple" && r.method != "normals")
    throw std::invalid_argument("unknown deformation method '" + r.method + "' (simple or normals)");
}

void WriteDeform(Json& json, const OperationRecord& r)
{
  json["method"] = r.method;
  json["attenuation"] = r.attenuation;
  json["kernel_size"] = r.kernelSize;
  json["sticky_edges"] = r.stickyEdges;
  json["auto_smooth"] = r.autoSmooth;
  json["keep_resolution"] = r.keepResolution;
  PutPoint(json, "gradient_direction", r.gradientDirection);
}

/// Sec. 4.14: the vector from the recorded centre to the release, and the kernel, scaled.
void WeightDeform(OperationRecord& r, double w)
{
  if (!r.release)
    return;
  const OperationRecord::Point from = r.center ? *r.center : (r.press ? *r.press : *r.release);
  const OperationRecord::Point d{ (*r.release)[0] - from[0], (*r.release)[1] - from[1], (*r.release)[2] - from[2] };
  const OperationRecord::Point scaled = Scaled(d, w);
  r.release = OperationRecord::Point{ from[0] + scaled[0], from[1] + scaled[1], from[2] + scaled[2] };
  r.kernelSize *= w;
}

void ValidateOutline(const OperationRecord& r)
{
  ValidateSliceEdit(r, "an outline");
  if (r.outline.size() < (r.closed ? 3u : 2u))
    throw std::invalid_argument(std::string("an outline needs at least ") + (r.closed ? "3 points (closed)" : "2 points"));
  if (!(r.strength >= 0.0 && r.strength <= 1.0))
    throw std::invalid_argument("an outline's strength must be in [0, 1]");
}

void WriteOutline(Json& json, const OperationRecord& r)
{
  json["outline"] = r.outline;
  json["closed"] = r.closed;
  json["strength"] = r.strength;
  json["attenuation"] = r.attenuation;
  json["kernel_size"] = r.kernelSize;
}

void WeightOutline(OperationRecord& r, double w)
{
  r.strength *= w;
  r.kernelSize *= w;
}

void ValidateTranslate(const OperationRecord& r)
{
  if (!r.vector)
    throw std::invalid_argument("a translation needs its vector");
}

void WeightTranslate(OperationRecord& r, double w)
{
  if (r.vector)
    r.vector = Scaled(*r.vector, w);
}

void ValidateRotate(const OperationRecord& r)
{
  if (!r.axis || ((*r.axis)[0] == 0.0 && (*r.axis)[1] == 0.0 && (*r.axis)[2] == 0.0))
    throw std::invalid_argument("a rotation needs a non-zero axis");
}

void WriteRotate(Json& json, const OperationRecord& r) { json["angle_degrees"] = r.angleDegrees; }
void WeightRotate(OperationRecord& r, double w) { r.angleDegrees *= w; }

void ValidateScale(const OperationRecord& r)
{
  if (!(r.factor > 0.0))
    throw std::invalid_argument("the scale factor must be positive");
}

void WriteScale(Json& json, const OperationRecord& r) { json["factor"] = r.factor; }
void WeightScale(OperationRecord& r, double w) { r.factor = 1.0 + w * (r.factor - 1.0); }

void ValidateSmooth(const OperationRecord& r)
{
  SmoothingMethodFromName(r.smoothing); // throws for an unknown name
  if (r.iterations < 1 || r.iterations > MaxSmoothingIterations)
    throw std::invalid_argument("smoothing iterations must be in [1, " + std::to_string(MaxSmoothingIterations) + "]");
}

void WriteSmooth(Json& json, const OperationRecord& r)
{
  json["smoothing"] = r.smoothing;
  json["iterations"] = r.iterations;
  json["vertices"] = r.vertices;
}

void WriteSubdivide(Json& json, const OperationRecord& r)
{
  json["faces"] = r.faces;
  json["uniform"] = r.uniform;
}

void ValidateDecimate(const OperationRecord& r)
{
  if (!(r.threshold > 0.0 && r.threshold <= 1.0))
    throw std::invalid_argument("the decimation threshold must be in (0, 1]");
}

void WriteDecimate(Json& json, const OperationRecord& r) { json["threshold"] = r.threshold; }

void ValidateInterpolate(const OperationRecord& r)
{
  if (r.vertex < 0)
    throw std::invalid_argument("an interpolation needs its vertex");
}

void WriteInterpolate(Json& json, const OperationRecord& r)
{
  json["vertex"] = r.vertex;
  json["vertices"] = r.vertices;
}

/// One row per kind: its JSON name; its checks beyond the common ones; the fields it carries in
/// JSON beyond the common ones (kind, label, mesh, item, slice, press, release, vector, axis,
/// centre); its propagation weighting (nullptr: replayed unweighted); how it is replayed
/// (nullptr: not replayable, a multi-mesh step).
struct OperationRow
{
  OperationKind kind;
  const char* name;
  void (*validate)(const OperationRecord&);
  void (*write)(Json&, const OperationRecord&);
  void (*weight)(OperationRecord&, double);
  std::string (*replay)(const OperationRecord&, OperationTarget&);
};

using Target = OperationTarget;
const OperationRow Rows[] = {
  { OperationKind::Deform, "deform", ValidateDeform, WriteDeform, WeightDeform,
    [](const OperationRecord& r, Target& t) { return t.Deform(r); } },
  { OperationKind::Translate, "translate", ValidateTranslate, nullptr, WeightTranslate,
    [](const OperationRecord& r, Target& t) { return t.Translate(r.vector.value()); } },
  { OperationKind::Rotate, "rotate", ValidateRotate, WriteRotate, WeightRotate,
    [](const OperationRecord& r, Target& t) { return t.Rotate(r.axis.value(), r.angleDegrees, r.center); } },
  { OperationKind::Scale, "scale", ValidateScale, WriteScale, WeightScale,
    [](const OperationRecord& r, Target& t) { return t.Scale(r.factor, r.center); } },
  { OperationKind::Smooth, "smooth", ValidateSmooth, WriteSmooth, nullptr,
    [](const OperationRecord& r, Target& t) { return t.Smooth(r.smoothing, r.iterations, r.vertices); } },
  { OperationKind::Subdivide, "subdivide", nullptr, WriteSubdivide, nullptr,
    [](const OperationRecord& r, Target& t) { return t.Subdivide(r.faces, r.uniform); } },
  { OperationKind::Decimate, "decimate", ValidateDecimate, WriteDecimate, nullptr,
    [](const OperationRecord& r, Target& t) { return t.Decimate(r.threshold); } },
  { OperationKind::Interpolate, "interpolate", ValidateInterpolate, WriteInterpolate, nullptr,
    [](const OperationRecord& r, Target& t) { return t.Interpolate(r.vertex, r.vertices); } },
  { OperationKind::DeformToOutline, "deform_to_outline", ValidateOutline, WriteOutline, WeightOutline,
    [](const OperationRecord& r, Target& t) { return t.DeformToOutline(r); } },
  { OperationKind::SetMesh, "set_mesh", nullptr, nullptr, nullptr, nullptr },
  { OperationKind::Propagate, "propagate", nullptr, nullptr, nullptr, nullptr },
  { OperationKind::TrackMesh, "track_mesh", nullptr, nullptr, nullptr, nullptr },
  { OperationKind::MeshFromLabelmap, "mesh_from_labelmap", nullptr, nullptr, nullptr, nullptr },
  { OperationKind::GrowFromClick, "grow_from_click", nullptr, nullptr, nullptr, nullptr },
};

const OperationRow& RowOf(OperationKind kind)
{
  for (const OperationRow& row : Rows)
    if (row.kind == kind)
      return row;
  throw std::invalid_argument("unknown operation kind " + std::to_string(static_cast<int>(kind)));
}

} // namespace

const char* OperationName(OperationKind kind) { return RowOf(kind).name; }

OperationKind OperationKindFromName(const std::string& name)
{
  for (const OperationRow& row : Rows)
    if (name == row.name)
      return row.kind;
  throw std::invalid_argument("unknown operation type '" + name + "'");
}

bool IsReplayable(OperationKind kind) { return RowOf(kind).replay != nullptr; }

bool IsMotion(OperationKind kind) { return RowOf(kind).weight != nullptr; }

void ValidateOperation(const OperationRecord& r)
{
  const OperationRow& row = RowOf(r.kind);
  if (!row.replay)
    throw std::invalid_argument(std::string("'") + row.name + "' changes several meshes and is not replayed");
  if (!Finite(r.press) || !Finite(r.release) || !Finite(r.vector) || !Finite(r.axis) || !Finite(r.center) ||
      !Finite(r.gradientDirection) || !std::isfinite(r.kernelSize) || !std::isfinite(r.angleDegrees) ||
      !std::isfinite(r.factor) || !std::isfinite(r.threshold) || !std::isfinite(r.strength) ||
      !std::all_of(r.outline.begin(), r.outline.end(), [](const OperationRecord::Point& p) { return Finite(p); }))
    throw std::invalid_argument(std::string("a number of the ") + row.name + " operation is not finite");
  auto negative = [](int i) { return i < 0; };
  if (std::any_of(r.vertices.begin(), r.vertices.end(), negative) || std::any_of(r.faces.begin(), r.faces.end(), negative))
    throw std::invalid_argument("vertex and face indices must not be negative");
  if (row.validate)
    row.validate(r);
}

const std::vector<std::string>& OperationTypes()
{
  static const std::vector<std::string> types = [] {
    std::vector<std::string> names;
    for (const OperationRow& row : Rows)
      if (row.replay)
        names.push_back(row.name);
    return names;
  }();
  return types;
}

OperationRecord WeightOperation(const OperationRecord& record, double weight)
{
  if (!(weight >= 0.0 && weight <= 1.0))
    throw std::invalid_argument("A propagation weight must be in [0, 1]");
  OperationRecord r = record;
  if (const auto scale = RowOf(r.kind).weight)
    scale(r, weight);
  return r;
}

std::string ReplayOperation(const OperationRecord& record, OperationTarget& target)
{
  const OperationRow& row = RowOf(record.kind);
  if (!row.replay)
    throw std::invalid_argument(std::string("'") + row.name + "' changes several meshes and is not replayed");
  return row.replay(record, target);
}

std::string OperationToJson(const OperationRecord& r)
{
  const OperationRow& row = RowOf(r.kind);
  Json json;
  json["type"] = row.name;
  json["label"] = r.label;
  json["mesh"] = r.meshID;
  if (r.item >= 0)
    json["item"] = r.item;
  if (r.sliceAxis >= 0)
  {
    json["slice_axis"] = r.sliceAxis;
    json["slice_index"] = r.sliceIndex;
  }
  PutPoint(json, "press", r.press);
  PutPoint(json, "release", r.release);
  PutPoint(json, "vector", r.vector);
  PutPoint(json, "axis", r.axis);
  PutPoint(json, "center", r.center);
  if (row.write)
    row.write(json, r);
  return json.dump();
}

OperationRecord OperationFromJson(const std::string& text)
{
  Json json;
  try
  {
    json = ParseBounded(text);
  }
  catch (const std::exception& error) // a syntax error, or too deep, or not finite
  {
    throw std::invalid_argument(std::string("Not a recorded operation: ") + error.what());
  }
  return RecordFromJson(json);
}

std::vector<OperationRecord> OperationsFromJson(const std::string& text)
{
  Json json;
  try
  {
    json = ParseBounded(text);
  }
  catch (const std::exception& error) // a syntax error, or too deep, or not finite
  {
    throw std::invalid_argument(std::string("Not a list of recorded operations: ") + error.what());
  }
  if (!json.is_array())
    throw std::invalid_argument("Not a list of recorded operations: expected a JSON array");
  std::vector<OperationRecord> records;
  for (size_t i = 0; i < json.size(); ++i)
  {
    try
    {
      records.push_back(RecordFromJson(json[i]));
    }
    catch (const std::invalid_argument& error)
    {
      throw std::invalid_argument("operation " + std::to_string(i) + ": " + error.what());
    }
  }
  return records;
}

std::string SliceOrientationName(const std::array<double, 3>& n)
{
  const double x = std::abs(n[0]), y = std::abs(n[1]), z = std::abs(n[2]);
  if (z >= x && z >= y)
    return "axial";
  return y >= x ? "coronal" : "sagittal";
}

} // namespace meshseg
