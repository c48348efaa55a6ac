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
    r.type = json.at("type").get<std::string>();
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
    ValidateOperation(r);
    return r;
  }
  catch (const Json::exception& error)
  {
    throw std::invalid_argument(std::string("Not a recorded operation: ") + error.what());
  }
}

} // namespace

void ValidateOperation(const OperationRecord& r)
{
  const auto& types = OperationTypes();
  if (std::find(types.begin(), types.end(), r.type) == types.end())
    throw std::invalid_argument("unknown operation type '" + r.type + "'");
  auto finite = [](const std::optional<OperationRecord::Point>& p) {
    return !p || std::all_of(p->begin(), p->end(), [](double v) { return std::isfinite(v); });
  };
  if (!finite(r.press) || !finite(r.release) || !finite(r.vector) || !finite(r.axis) || !finite(r.center) ||
      !finite(r.gradientDirection) || !std::isfinite(r.kernelSize) || !std::isfinite(r.angleDegrees) ||
      !std::isfinite(r.factor) || !std::isfinite(r.threshold))
    throw std::invalid_argument("a number of the " + r.type + " operation is not finite");
  auto negative = [](int i) { return i < 0; };
  if (std::any_of(r.vertices.begin(), r.vertices.end(), negative) || std::any_of(r.faces.begin(), r.faces.end(), negative))
    throw std::invalid_argument("vertex and face indices must not be negative");
  if (r.type == "deform")
  {
    if (r.sliceAxis < 0 || r.sliceAxis > 2 || r.sliceIndex < 0)
      throw std::invalid_argument("a deformation needs slice_axis 0, 1 or 2 and a slice_index >= 0");
    if (!r.press || !r.release)
      throw std::invalid_argument("a deformation needs its press and release positions");
    if (!(r.kernelSize > 0.0))
      throw std::invalid_argument("the kernel size must be positive");
    if (r.method != "simple" && r.method != "normals")
      throw std::invalid_argument("unknown deformation method '" + r.method + "' (simple or normals)");
    if (r.attenuation != "gauss" && r.attenuation != "cubic")
      throw std::invalid_argument("unknown attenuation '" + r.attenuation + "' (gauss or cubic)");
  }
  if (r.type == "translate" && !r.vector)
    throw std::invalid_argument("a translation needs its vector");
  if (r.type == "rotate" && (!r.axis || ((*r.axis)[0] == 0.0 && (*r.axis)[1] == 0.0 && (*r.axis)[2] == 0.0)))
    throw std::invalid_argument("a rotation needs a non-zero axis");
  if (r.type == "scale" && !(r.factor > 0.0))
    throw std::invalid_argument("the scale factor must be positive");
  if (r.type == "smooth")
  {
    SmoothingMethodFromName(r.smoothing); // throws for an unknown name
    if (r.iterations < 1 || r.iterations > MaxSmoothingIterations)
      throw std::invalid_argument("smoothing iterations must be in [1, " + std::to_string(MaxSmoothingIterations) + "]");
  }
  if (r.type == "decimate" && !(r.threshold > 0.0 && r.threshold <= 1.0))
    throw std::invalid_argument("the decimation threshold must be in (0, 1]");
  if (r.type == "interpolate" && r.vertex < 0)
    throw std::invalid_argument("an interpolation needs its vertex");
}

const std::vector<std::string>& OperationTypes()
{
  static const std::vector<std::string> types{ "deform", "translate", "rotate", "scale",
                                               "smooth", "subdivide", "decimate", "interpolate" };
  return types;
}

std::string OperationToJson(const OperationRecord& r)
{
  Json json;
  json["type"] = r.type;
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
  if (r.type == "deform")
  {
    json["method"] = r.method;
    json["attenuation"] = r.attenuation;
    json["kernel_size"] = r.kernelSize;
    json["sticky_edges"] = r.stickyEdges;
    json["auto_smooth"] = r.autoSmooth;
    json["keep_resolution"] = r.keepResolution;
    PutPoint(json, "gradient_direction", r.gradientDirection);
  }
  PutPoint(json, "vector", r.vector);
  PutPoint(json, "axis", r.axis);
  if (r.type == "rotate")
    json["angle_degrees"] = r.angleDegrees;
  if (r.type == "scale")
    json["factor"] = r.factor;
  PutPoint(json, "center", r.center);
  if (r.type == "smooth")
  {
    json["smoothing"] = r.smoothing;
    json["iterations"] = r.iterations;
    json["vertices"] = r.vertices;
  }
  if (r.type == "subdivide")
  {
    json["faces"] = r.faces;
    json["uniform"] = r.uniform;
  }
  if (r.type == "decimate")
    json["threshold"] = r.threshold;
  if (r.type == "interpolate")
  {
    json["vertex"] = r.vertex;
    json["vertices"] = r.vertices;
  }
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
