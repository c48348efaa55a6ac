#include "MeshSegOperation.h"

#include <nlohmann/json.hpp>

#include <algorithm>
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

OperationRecord RecordFromJson(const Json& json)
{
  try
  {
    if (!json.is_object())
      throw std::invalid_argument("expected a JSON object");
    OperationRecord r;
    r.type = json.at("type").get<std::string>();
    const auto& types = OperationTypes();
    if (std::find(types.begin(), types.end(), r.type) == types.end())
      throw std::invalid_argument("unknown operation type '" + r.type + "'");
    r.label = json.value("label", "");
    r.meshID = json.value("mesh", "");
    r.item = json.value("item", -1);
    r.sliceAxis = json.value("slice_axis", -1);
    r.sliceIndex = json.value("slice_index", -1);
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
    r.iterations = json.value("iterations", 0);
    r.vertices = json.value("vertices", std::vector<int>());
    r.faces = json.value("faces", std::vector<int>());
    r.uniform = json.value("uniform", false);
    r.threshold = json.value("threshold", 0.0);
    r.vertex = json.value("vertex", -1);
    return r;
  }
  catch (const Json::exception& error)
  {
    throw std::invalid_argument(std::string("Not a recorded operation: ") + error.what());
  }
}

} // namespace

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
      throw std::invalid_argument("Operation " + std::to_string(i) + ": " + error.what());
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
