#include "MeshSegSegmentationFile.h"

#include "MeshSegErrors.h"
#include "MeshSegFileUtilities.h"
#include "MeshSegText.h"
#include "MeshSegVolumeIO.h"

#include <itkImage.h>
#include <zlib.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <regex>
#include <set>
#include <stdexcept>
#include <type_traits>

namespace meshseg {

namespace {

const char* const BinaryLabelmap = "Binary labelmap";

/// The shortest text that reads back as the same double.
std::string Number(double value)
{
  if (value == 0.0)
    value = 0.0; // no "-0"
  char text[32];
  const auto result = std::to_chars(text, text + sizeof(text), value);
  return std::string(text, result.ptr);
}

/// Exactly \p count numbers (whole numbers for an integer T, finite ones for a floating-point T)
/// separated by white space; false otherwise.
template <typename T> bool ParseNumbers(const std::string& text, T* values, size_t count)
{
  const std::vector<std::string> words = SplitWords(text);
  if (words.size() != count)
    return false;
  for (size_t i = 0; i < count; ++i)
  {
    const char* end = words[i].data() + words[i].size();
    const auto result = std::from_chars(words[i].data(), end, values[i]);
    if (result.ec != std::errc() || result.ptr != end)
      return false;
    if constexpr (std::is_floating_point_v<T>)
      if (!std::isfinite(values[i]))
        return false;
  }
  return true;
}

/// NRRD's escapes in a key/value pair's value: a backslash and a line break.
std::string Escaped(const std::string& value)
{
  std::string text;
  for (char c : value)
  {
    if (c == '\\')
      text += "\\\\";
    else if (c == '\n')
      text += "\\n";
    else
      text += c;
  }
  return text;
}

std::array<size_t, 3> SizeOf(const FloatImage3& image)
{
  const auto size = image.GetLargestPossibleRegion().GetSize();
  return { size[0], size[1], size[2] };
}

bool EmptyExtent(const std::array<int, 6>& e) { return e[0] > e[1] || e[2] > e[3] || e[4] > e[5]; }

std::string ExtentText(const std::array<int, 6>& e)
{
  std::string text;
  for (int i = 0; i < 6; ++i)
    text += (i ? " " : "") + std::to_string(e[i]);
  return text;
}

/// The segment's fields, each read once; what names a segment in messages.
class SegmentFields
{
public:
  SegmentFields(const std::map<std::string, std::string>& fields, int index, std::string what)
    : Fields(fields), Prefix("Segment" + std::to_string(index) + "_"), What(std::move(what)) {}

  bool Has(const char* key) const { return this->Fields.count(this->Prefix + key) > 0; }
  const std::string& Text(const char* key) const { return this->Fields.at(this->Prefix + key); }
  /// \p key's value, which must be "0" or "1"; \p fallback when absent.
  bool Flag(const char* key, bool fallback) const
  {
    if (!this->Has(key))
      return fallback;
    const std::string value = SplitWords(this->Text(key)).empty() ? "" : SplitWords(this->Text(key)).front();
    if (value != "0" && value != "1")
      throw this->Wrong(key, "is not 0 or 1");
    return value == "1";
  }
  DataError Wrong(const char* key, const std::string& why) const
  {
    return DataError(this->What + ": " + this->Prefix + key + " '" + this->Text(key) + "' " + why);
  }

private:
  const std::map<std::string, std::string>& Fields;
  std::string Prefix;
  std::string What;
};

/// How many segments the file describes: Segment0_ID to Segment(n-1)_ID, with no field of a
/// segment outside that range.
int CountSegments(const std::map<std::string, std::string>& fields, const std::string& what)
{
  static const std::regex segmentKey("Segment([0-9]+)_([A-Za-z]+)");
  int count = 0;
  while (fields.count("Segment" + std::to_string(count) + "_ID"))
    ++count;
  for (const auto& [key, value] : fields)
  {
    std::smatch match;
    if (!std::regex_match(key, match, segmentKey))
      continue;
    const std::string number = match[1].str();
    if (number.size() > 9 || std::stoi(number) >= count)
      throw DataError(what + ": " + key + " belongs to no segment (Segment" + number + "_ID is missing" +
                      (count ? "; segments are numbered 0 to " + std::to_string(count - 1) + ")" : ")"));
  }
  return count;
}

void CheckWholeLabels(const FloatImage3& layer, size_t index, const std::string& what)
{
  const float* voxels = layer.GetBufferPointer();
  const size_t count = layer.GetLargestPossibleRegion().GetNumberOfPixels();
  const float* bad = std::find_if(voxels, voxels + count, [](float v) { return v != std::round(v) || v < 0.0f; });
  if (bad != voxels + count)
    throw DataError(what + ": layer " + std::to_string(index) + " holds the voxel value " + Number(*bad) +
                    ", which is not a label (labels are whole numbers, 0 for background)");
}

SegmentDescription ReadSegment(const std::map<std::string, std::string>& fields, int index,
                               const std::vector<FloatImage3Pointer>& layers, const std::string& what)
{
  const SegmentFields f(fields, index, what);
  SegmentDescription segment;
  segment.id = f.Text("ID");
  if (segment.id.empty())
    throw f.Wrong("ID", "is empty");
  segment.name = f.Has("Name") && !f.Text("Name").empty() ? f.Text("Name") : segment.id;
  if (f.Has("Color"))
  {
    double rgb[3];
    if (!ParseNumbers(f.Text("Color"), rgb, 3) || std::any_of(rgb, rgb + 3, [](double c) { return c < 0.0 || c > 1.0; }))
      throw f.Wrong("Color", "is not three numbers from 0 to 1");
    segment.color = { rgb[0], rgb[1], rgb[2] };
  }
  else
    segment.color = DefaultSegmentColor(index);
  segment.nameAutoGenerated = f.Flag("NameAutoGenerated", false);
  segment.colorAutoGenerated = f.Flag("ColorAutoGenerated", !f.Has("Color"));
  // Without a layer field each segment has its own layer (Slicer's reader); without a label value 1.
  segment.layer = index;
  if (f.Has("Layer") && !ParseNumbers(f.Text("Layer"), &segment.layer, 1))
    throw f.Wrong("Layer", "is not a whole number");
  const int layerCount = static_cast<int>(std::max<size_t>(layers.size(), 1));
  if (segment.layer < 0 || segment.layer >= layerCount)
    throw DataError(what + ": Segment" + std::to_string(index) +
                    (f.Has("Layer") ? "_Layer is " : " has no _Layer field, so its layer is its number, ") +
                    std::to_string(segment.layer) + ", but the file has " + std::to_string(layerCount) + " layer" +
                    (layerCount == 1 ? "" : "s"));
  if (f.Has("LabelValue") && !ParseNumbers(f.Text("LabelValue"), &segment.labelValue, 1))
    throw f.Wrong("LabelValue", "is not a whole number");
  if (segment.labelValue <= 0 || segment.labelValue > 16777216)
    throw DataError(what + ": Segment" + std::to_string(index) + "_LabelValue is " +
                    std::to_string(segment.labelValue) + "; a segment's label is from 1 to 16777216 (0 is background)");
  if (!layers.empty())
  {
    const auto size = SizeOf(*layers[segment.layer]);
    segment.extent = { 0, int(size[0]) - 1, 0, int(size[1]) - 1, 0, int(size[2]) - 1 }; // Slicer: the whole layer
    if (f.Has("Extent"))
    {
      if (!ParseNumbers(f.Text("Extent"), segment.extent.data(), 6))
        throw f.Wrong("Extent", "is not six whole numbers (minI maxI minJ maxJ minK maxK)");
      if (!EmptyExtent(segment.extent))
        for (int axis = 0; axis < 3; ++axis)
          if (segment.extent[2 * axis] < 0 || segment.extent[2 * axis + 1] >= int(size[axis]))
            throw f.Wrong("Extent", "lies outside the image (" + std::to_string(size[0]) + " x " + std::to_string(size[1]) +
                                      " x " + std::to_string(size[2]) + " voxels)");
    }
  }
  else
    segment.extent = { 0, -1, 0, -1, 0, -1 };
  if (f.Has("Tags"))
  {
    const std::string& tags = f.Text("Tags");
    size_t start = 0;
    while (start < tags.size())
    {
      size_t end = tags.find('|', start);
      if (end == std::string::npos)
        end = tags.size();
      const std::string tag = tags.substr(start, end - start);
      const size_t colon = tag.find(':');
      if (colon != std::string::npos && colon > 0) // Slicer's reader skips a tag without a key
        segment.tags.emplace_back(tag.substr(0, colon), tag.substr(colon + 1));
      start = end + 1;
    }
  }
  return segment;
}

/// NRRD's name of a component type ITK names.
const char* NrrdType(const std::string& componentType)
{
  if (componentType == "unsigned_char")
    return "unsigned char";
  if (componentType == "unsigned_short")
    return "unsigned short";
  if (componentType == "short")
    return "short";
  return "int";
}

template <typename T> void AppendVoxels(const std::vector<FloatImage3Pointer>& layers, std::string& bytes)
{
  const size_t voxels = layers.front()->GetLargestPossibleRegion().GetNumberOfPixels();
  const size_t start = bytes.size();
  bytes.resize(start + voxels * layers.size() * sizeof(T));
  char* out = bytes.data() + start;
  for (size_t v = 0; v < voxels; ++v)
    for (const FloatImage3Pointer& layer : layers) // the list axis is the fastest
    {
      const T value = static_cast<T>(layer->GetBufferPointer()[v]);
      std::memcpy(out, &value, sizeof(T)); // little-endian, as the header says
      out += sizeof(T);
    }
}

std::string Gzipped(const std::string& data, const std::string& path)
{
  z_stream stream{};
  if (deflateInit2(&stream, Z_DEFAULT_COMPRESSION, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK)
    throw FileError(FileError::Reason::Unwritable, "Cannot write '" + path + "': the compressor did not start");
  std::string out(deflateBound(&stream, data.size()), '\0');
  stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
  stream.avail_in = static_cast<uInt>(data.size());
  stream.next_out = reinterpret_cast<Bytef*>(out.data());
  stream.avail_out = static_cast<uInt>(out.size());
  const int status = deflate(&stream, Z_FINISH);
  out.resize(stream.total_out);
  deflateEnd(&stream);
  if (status != Z_STREAM_END)
    throw FileError(FileError::Reason::Unwritable, "Cannot write '" + path + "': compression failed");
  return out;
}

void CheckForWriting(const SegmentationFile& file, const std::string& what)
{
  const FloatImage3* first = file.layers.empty() ? nullptr : file.layers.front().GetPointer();
  for (size_t i = 0; i < file.layers.size(); ++i)
  {
    const FloatImage3* layer = file.layers[i];
    ValidateImage(layer, what + ": layer " + std::to_string(i));
    if (SizeOf(*layer) != SizeOf(*first) || layer->GetOrigin() != first->GetOrigin() ||
        layer->GetSpacing() != first->GetSpacing() || layer->GetDirection() != first->GetDirection())
      throw std::invalid_argument(what + ": layer " + std::to_string(i) + " is not on layer 0's grid");
    CheckWholeLabels(*layer, i, what);
  }
  std::set<std::string> ids;
  std::set<std::pair<int, int>> labels;
  for (const SegmentDescription& s : file.segments)
  {
    if (s.id.empty() || !ids.insert(s.id).second)
      throw std::invalid_argument(what + ": segment IDs must be unique and not empty ('" + s.id + "')");
    if (s.layer < 0 || s.layer >= int(std::max<size_t>(file.layers.size(), 1)))
      throw std::invalid_argument(what + ": segment '" + s.id + "' is in layer " + std::to_string(s.layer) +
                                  " of " + std::to_string(file.layers.size()));
    if (s.labelValue <= 0 || s.labelValue > 16777216 || !labels.insert({ s.layer, s.labelValue }).second)
      throw std::invalid_argument(what + ": segment '" + s.id + "' has label value " + std::to_string(s.labelValue) +
                                  ", not from 1 to 16777216 or that of another segment in its layer");
    for (double c : s.color)
      if (!(c >= 0.0 && c <= 1.0))
        throw std::invalid_argument(what + ": segment '" + s.id + "' has a colour outside 0..1");
    for (const auto& [key, value] : s.tags)
      if (key.find_first_of(":|") != std::string::npos || value.find('|') != std::string::npos)
        throw std::invalid_argument(what + ": segment '" + s.id + "' has the tag '" + key + ":" + value +
                                    "', but a tag's key holds no ':' or '|' and its value no '|'");
  }
}

} // namespace

std::array<double, 3> DefaultSegmentColor(int index)
{
  // Distinct colours for segments that come without one (those of 3D Slicer's first segments).
  static const std::array<double, 3> palette[] = {
    { 0.501961, 0.682353, 0.501961 }, { 0.945098, 0.839216, 0.568627 }, { 0.694118, 0.478431, 0.396078 },
    { 0.435294, 0.721569, 0.823529 }, { 0.847059, 0.396078, 0.309804 }, { 0.866667, 0.509804, 0.396078 },
    { 0.564706, 0.933333, 0.564706 }, { 0.752941, 0.407843, 0.345098 }, { 0.862745, 0.960784, 0.078431 },
    { 0.305882, 0.247059, 0.0 },      { 1.0, 0.980392, 0.862745 },      { 0.901961, 0.862745, 0.27451 },
  };
  return palette[static_cast<size_t>(std::abs(index)) % (sizeof(palette) / sizeof(palette[0]))];
}

bool IsSegmentationFilePath(const std::string& path)
{
  const std::string name = LowerCase(path);
  return name.size() > 9 && name.compare(name.size() - 9, 9, ".seg.nrrd") == 0;
}

SegmentationFile ReadSegmentationFile(const std::string& path)
{
  const std::string what = "'" + path + "'";
  const std::map<std::string, std::string> fields = ReadVolumeFields(path);
  for (const char* key : { "Segmentation_MasterRepresentation", "Segmentation_SourceRepresentation" })
  {
    const auto found = fields.find(key);
    if (found != fields.end() && found->second != BinaryLabelmap)
      throw DataError(what + ": " + key + " is '" + found->second + "'; only '" + BinaryLabelmap +
                      "' segmentations can be read");
  }
  SegmentationFile file;
  for (LoadedVolume& volume : ReadVolumeSeries(path))
    file.layers.push_back(volume.image);
  for (size_t i = 0; i < file.layers.size(); ++i)
    CheckWholeLabels(*file.layers[i], i, what);
  if (file.layers.size() == 1 && SizeOf(*file.layers.front()) == std::array<size_t, 3>{ 1, 1, 1 })
    file.layers.clear(); // one voxel: no image data (Slicer's empty segmentation)

  const auto offset = fields.find("Segmentation_ReferenceImageExtentOffset");
  if (offset != fields.end() && !ParseNumbers(offset->second, file.referenceImageExtentOffset.data(), 3))
    throw DataError(what + ": Segmentation_ReferenceImageExtentOffset '" + offset->second +
                    "' is not three whole numbers");
  const auto contained = fields.find("Segmentation_ContainedRepresentationNames");
  file.containedRepresentationNames = contained != fields.end() ? contained->second : "";
  const auto conversion = fields.find("Segmentation_ConversionParameters");
  file.conversionParameters = conversion != fields.end() ? conversion->second : "";

  const int count = CountSegments(fields, what);
  std::set<std::string> ids;
  std::set<std::pair<int, int>> labels;
  for (int index = 0; index < count; ++index)
  {
    SegmentDescription segment = ReadSegment(fields, index, file.layers, what);
    if (!ids.insert(segment.id).second)
      throw DataError(what + ": Segment" + std::to_string(index) + "_ID '" + segment.id + "' is another segment's ID");
    if (!labels.insert({ segment.layer, segment.labelValue }).second)
      throw DataError(what + ": Segment" + std::to_string(index) + " has label value " +
                      std::to_string(segment.labelValue) + " in layer " + std::to_string(segment.layer) +
                      ", as another segment has");
    file.segments.push_back(std::move(segment));
  }
  return file;
}

void WriteSegmentationFile(const SegmentationFile& file, const std::string& path)
{
  const std::string what = "Cannot write '" + path + "'";
  if (!IsSegmentationFilePath(path))
    throw FileError(FileError::Reason::Unwritable, what + ": a segmentation file's name ends in .seg.nrrd");
  CheckForWriting(file, what);

  // Without image data, one voxel of background on a unit grid (the developer guide's rule).
  std::vector<FloatImage3Pointer> layers = file.layers;
  if (layers.empty())
  {
    auto voxel = FloatImage3::New();
    FloatImage3::RegionType region;
    region.SetSize({ { 1, 1, 1 } });
    voxel->SetRegions(region);
    voxel->Allocate(true);
    layers.push_back(voxel);
  }
  float highest = 0.0f;
  for (const FloatImage3Pointer& layer : layers)
  {
    const float* v = layer->GetBufferPointer();
    highest = std::max(highest, *std::max_element(v, v + layer->GetLargestPossibleRegion().GetNumberOfPixels()));
  }
  std::vector<double> values{ double(highest) };
  for (const SegmentDescription& s : file.segments)
    values.push_back(s.labelValue);
  const std::string componentType = LabelComponentType(values);

  const FloatImage3& grid = *layers.front();
  const auto size = SizeOf(grid);
  const bool list = layers.size() > 1;
  std::string header = "NRRD0004\ntype: " + std::string(NrrdType(componentType)) +
                       "\ndimension: " + (list ? "4" : "3") + "\nspace: left-posterior-superior\nsizes:";
  if (list)
    header += " " + std::to_string(layers.size());
  for (size_t s : size)
    header += " " + std::to_string(s);
  header += "\nspace directions:";
  if (list)
    header += " none";
  for (unsigned axis = 0; axis < 3; ++axis)
  {
    header += " (";
    for (unsigned row = 0; row < 3; ++row)
      header += (row ? "," : "") + Number(grid.GetDirection()(row, axis) * grid.GetSpacing()[axis]);
    header += ")";
  }
  header += std::string("\nkinds: ") + (list ? "list " : "") + "domain domain domain\n";
  if (componentType != "unsigned_char")
    header += "endian: little\n";
  header += "encoding: gzip\nspace origin: (" + Number(grid.GetOrigin()[0]) + "," + Number(grid.GetOrigin()[1]) + "," +
            Number(grid.GetOrigin()[2]) + ")\n";

  std::map<std::string, std::string> fields;
  const auto& o = file.referenceImageExtentOffset;
  fields["Segmentation_ContainedRepresentationNames"] = file.containedRepresentationNames;
  fields["Segmentation_ConversionParameters"] = file.conversionParameters;
  fields["Segmentation_MasterRepresentation"] = BinaryLabelmap;
  fields["Segmentation_SourceRepresentation"] = BinaryLabelmap;
  fields["Segmentation_ReferenceImageExtentOffset"] = std::to_string(o[0]) + " " + std::to_string(o[1]) + " " + std::to_string(o[2]);
  for (size_t n = 0; n < file.segments.size(); ++n)
  {
    const SegmentDescription& s = file.segments[n];
    const std::string prefix = "Segment" + std::to_string(n) + "_";
    fields[prefix + "ID"] = s.id;
    fields[prefix + "Name"] = s.name;
    fields[prefix + "NameAutoGenerated"] = s.nameAutoGenerated ? "1" : "0";
    fields[prefix + "Color"] = Number(s.color[0]) + " " + Number(s.color[1]) + " " + Number(s.color[2]);
    fields[prefix + "ColorAutoGenerated"] = s.colorAutoGenerated ? "1" : "0";
    fields[prefix + "Extent"] = ExtentText(file.layers.empty() ? std::array<int, 6>{ { 0, -1, 0, -1, 0, -1 } } : s.extent);
    fields[prefix + "LabelValue"] = std::to_string(s.labelValue);
    fields[prefix + "Layer"] = std::to_string(s.layer);
    std::string tags;
    for (const auto& [key, value] : s.tags)
      tags += key + ":" + value + "|";
    fields[prefix + "Tags"] = tags;
  }
  for (const auto& [key, value] : fields)
    header += key + ":=" + Escaped(value) + "\n";
  header += "\n";

  std::string voxels;
  if (componentType == "unsigned_char")
    AppendVoxels<uint8_t>(layers, voxels);
  else if (componentType == "unsigned_short")
    AppendVoxels<uint16_t>(layers, voxels);
  else if (componentType == "short")
    AppendVoxels<int16_t>(layers, voxels);
  else
    AppendVoxels<int32_t>(layers, voxels);
  const std::string bytes = header + Gzipped(voxels, path);
  WriteAtomically(path, [&](const std::string& temporary) { WriteBytes(temporary, bytes); });
}

} // namespace meshseg
