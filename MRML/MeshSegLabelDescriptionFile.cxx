#include "MeshSegLabelDescriptionFile.h"

#include "MeshSegErrors.h"
#include "MeshSegFileUtilities.h"
#include "MeshSegFormat.h"

#include <charconv>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace meshseg {

namespace {

/// The next white-space separated word of \p line from \p position, as a number.
template <typename T> bool NextNumber(const std::string& line, size_t& position, T& value)
{
  position = line.find_first_not_of(" \t", position);
  if (position == std::string::npos)
    return false;
  const size_t end = std::min(line.find_first_of(" \t", position), line.size());
  const auto result = std::from_chars(line.data() + position, line.data() + end, value);
  const bool whole = result.ec == std::errc() && result.ptr == line.data() + end;
  position = end;
  return whole;
}

LabelDescription ParseLine(const std::string& line, const std::string& where)
{
  LabelDescription label;
  size_t position = 0;
  int visible = 0, meshVisible = 0;
  if (!NextNumber(line, position, label.value) || !NextNumber(line, position, label.rgb[0]) ||
      !NextNumber(line, position, label.rgb[1]) || !NextNumber(line, position, label.rgb[2]) ||
      !NextNumber(line, position, label.opacity) || !NextNumber(line, position, visible) ||
      !NextNumber(line, position, meshVisible))
    throw DataError(where + ": expected IDX R G B A VIS MSH \"LABEL\" (whole numbers, A a number)");
  if (label.value < 0)
    throw DataError(where + ": the label value " + std::to_string(label.value) + " is negative");
  for (int c : label.rgb)
    if (c < 0 || c > 255)
      throw DataError(where + ": a colour component " + std::to_string(c) + " is outside 0..255");
  if (!(label.opacity >= 0.0 && label.opacity <= 1.0))
    throw DataError(where + ": the opacity " + Format("%g", label.opacity) + " is outside 0..1");
  if ((visible != 0 && visible != 1) || (meshVisible != 0 && meshVisible != 1))
    throw DataError(where + ": VIS and MSH are 0 or 1");
  label.visible = visible == 1;
  label.meshVisible = meshVisible == 1;
  const size_t open = line.find_first_not_of(" \t", position);
  const size_t close = line.find_last_not_of(" \t\r");
  if (open == std::string::npos || line[open] != '"' || close <= open || line[close] != '"')
    throw DataError(where + ": the label's name is not in double quotes");
  label.name = line.substr(open + 1, close - open - 1);
  return label;
}

} // namespace

std::string LabelDescriptionPathFor(const std::string& labelmapPath)
{
  const std::string extension = FileExtension(labelmapPath);
  return labelmapPath.substr(0, labelmapPath.size() - extension.size()) + ".label.txt";
}

std::vector<LabelDescription> ReadLabelDescriptionFile(const std::string& path)
{
  RequireExistingPath(path);
  std::ifstream in(path, std::ios::binary);
  if (!in || fs::is_directory(path))
    throw FileError(FileError::Reason::Unreadable, "Cannot read '" + path + "'");
  RequireAllocation(static_cast<double>(fs::file_size(path)) * 8.0, "'" + path + "'");
  std::vector<LabelDescription> labels;
  std::set<int> values;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number)
  {
    const size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#')
      continue;
    const std::string where = "'" + path + "' line " + std::to_string(number);
    LabelDescription label = ParseLine(line, where);
    if (!values.insert(label.value).second)
      throw DataError(where + ": label " + std::to_string(label.value) + " is listed twice");
    labels.push_back(std::move(label));
  }
  if (in.bad())
    throw FileError(FileError::Reason::Unreadable, "Cannot read '" + path + "'");
  return labels;
}

void WriteLabelDescriptionFile(const std::vector<LabelDescription>& labels, const std::string& path)
{
  std::ostringstream text;
  text << "################################################\n"
          "# ITK-SnAP Label Description File\n"
          "# File format: \n"
          "# IDX   -R-  -G-  -B-  -A--  VIS MSH  LABEL\n"
          "# Fields: \n"
          "#    IDX:   Zero-based index \n"
          "#    -R-:   Red color component (0..255)\n"
          "#    -G-:   Green color component (0..255)\n"
          "#    -B-:   Blue color component (0..255)\n"
          "#    -A-:   Label transparency (0.00 .. 1.00)\n"
          "#    VIS:   Label visibility (0 or 1)\n"
          "#    MSH:   Label mesh visibility (0 or 1)\n"
          "#  LABEL:   Label description \n"
          "################################################\n";
  auto line = [&](const LabelDescription& l) {
    text << Format("%5d %5d %4d %4d %8g %2d %2d    \"", l.value, l.rgb[0], l.rgb[1], l.rgb[2], l.opacity,
                   l.visible ? 1 : 0, l.meshVisible ? 1 : 0)
         << l.name << "\"\n";
  };
  line({ 0, { { 0, 0, 0 } }, 0.0, false, false, "Clear Label" });
  std::set<int> values{ 0 };
  for (const LabelDescription& l : labels)
  {
    if (l.value <= 0 || !values.insert(l.value).second)
      throw std::invalid_argument("Cannot write '" + path + "': label " + std::to_string(l.value) +
                                  " is not above 0 or is listed twice");
    for (int c : l.rgb)
      if (c < 0 || c > 255)
        throw std::invalid_argument("Cannot write '" + path + "': a colour component is outside 0..255");
    if (!(l.opacity >= 0.0 && l.opacity <= 1.0) || l.name.find_first_of("\r\n") != std::string::npos)
      throw std::invalid_argument("Cannot write '" + path + "': label " + std::to_string(l.value) +
                                  " has an opacity outside 0..1 or a line break in its name");
    line(l);
  }
  const std::string bytes = text.str();
  WriteAtomically(path, [&](const std::string& temporary) { WriteBytes(temporary, bytes); });
}

} // namespace meshseg
