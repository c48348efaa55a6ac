#include "vtkMRMLMeshSegNode.h"

#include "MeshSegErrors.h"

#include <vtkXMLDataElement.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <vector>

void vtkMRMLMeshSegNode::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ID: " << this->ID << "\n" << indent << "Name: " << this->Name << "\n";
}

void vtkMRMLMeshSegNode::SetName(const std::string& name)
{
  if (name == this->Name)
    return;
  this->Name = name;
  this->Modified();
}

bool vtkMRMLMeshSegNode::StartModify()
{
  const bool previous = this->ModifiedEventsDisabled;
  this->ModifiedEventsDisabled = true;
  return previous;
}

void vtkMRMLMeshSegNode::EndModify(bool previouslyDisabled)
{
  this->ModifiedEventsDisabled = previouslyDisabled;
  if (previouslyDisabled)
    return;
  const std::set<unsigned long> custom = std::move(this->PendingCustomEvents);
  this->PendingCustomEvents.clear();
  for (unsigned long eventId : custom)
    this->InvokeEvent(eventId, this);
  if (this->ModifiedEventPending)
  {
    this->ModifiedEventPending = false;
    this->Superclass::Modified();
  }
}

void vtkMRMLMeshSegNode::Modified()
{
  if (this->ModifiedEventsDisabled)
  {
    this->ModifiedEventPending = true;
    return;
  }
  this->Superclass::Modified();
}

void vtkMRMLMeshSegNode::InvokeCustomModifiedEvent(unsigned long eventId)
{
  if (this->ModifiedEventsDisabled)
  {
    this->PendingCustomEvents.insert(eventId);
    return;
  }
  this->InvokeEvent(eventId, this);
}

void vtkMRMLMeshSegNode::WriteXML(vtkXMLDataElement* element, const MeshSegSceneFileContext&) const
{
  element->SetAttribute("id", this->ID.c_str());
  element->SetAttribute("name", this->Name.c_str());
}

void vtkMRMLMeshSegNode::ReadXML(const vtkXMLDataElement* element, const MeshSegSceneFileContext&)
{
  const char* name = const_cast<vtkXMLDataElement*>(element)->GetAttribute("name");
  this->Name = name ? name : "";
}

namespace {

std::string Describe(const vtkXMLDataElement* element, const char* name)
{
  auto* e = const_cast<vtkXMLDataElement*>(element);
  const char* id = e->GetAttribute("id");
  return std::string(e->GetName() ? e->GetName() : "?") + " element '" + (id ? id : "") + "': attribute " + name;
}

/// Exactly \p count finite numbers separated by white space.
bool ParseNumbers(const char* text, double* values, int count)
{
  const char* p = text;
  for (int i = 0; i < count; ++i)
  {
    char* end = nullptr;
    errno = 0;
    values[i] = std::strtod(p, &end);
    if (end == p || errno == ERANGE || !std::isfinite(values[i]))
      return false;
    p = end;
  }
  while (*p && std::isspace(static_cast<unsigned char>(*p)))
    ++p;
  return *p == '\0';
}

} // namespace

std::string MeshSegSceneFileContext::DataFile(const char* fileName, const std::string& element) const
{
  namespace fs = std::filesystem;
  if (!fileName || !*fileName)
    throw meshseg::DataError(element + " has no fileName");
  const fs::path name(fileName);
  const bool leaves = name.is_absolute() || std::any_of(name.begin(), name.end(), [](const fs::path& part) {
    return part == "..";
  });
  std::error_code ec;
  const fs::path root = fs::weakly_canonical(fs::absolute(this->folder, ec), ec);
  const fs::path resolved = fs::weakly_canonical(root / name, ec);
  const auto mismatch = std::mismatch(root.begin(), root.end(), resolved.begin(), resolved.end());
  if (leaves || ec || mismatch.first != root.end())
    throw meshseg::DataError(element + ": the data file '" + std::string(fileName) +
                             "' is not inside the scene's folder; scene files name their data files relative to it");
  return (fs::path(this->folder) / name).string();
}

void vtkMRMLMeshSegNode::ReadNumbersAttribute(const vtkXMLDataElement* element, const char* name, double* values, int count)
{
  const char* text = const_cast<vtkXMLDataElement*>(element)->GetAttribute(name);
  if (!text)
    return;
  std::vector<double> parsed(count);
  if (!ParseNumbers(text, parsed.data(), count))
    throw meshseg::DataError(Describe(element, name) + " must be " + std::to_string(count) + " finite number" +
                             (count == 1 ? "" : "s") + ", got '" + text + "'");
  std::copy(parsed.begin(), parsed.end(), values);
}

void vtkMRMLMeshSegNode::ReadNumberAttribute(const vtkXMLDataElement* element, const char* name, double& value)
{
  ReadNumbersAttribute(element, name, &value, 1);
}

void vtkMRMLMeshSegNode::ReadNumberAttribute(const vtkXMLDataElement* element, const char* name, int& value)
{
  double number = value;
  ReadNumbersAttribute(element, name, &number, 1);
  if (number != std::floor(number) || std::abs(number) > std::numeric_limits<int>::max())
    throw meshseg::DataError(Describe(element, name) + " must be an integer, got '" +
                             const_cast<vtkXMLDataElement*>(element)->GetAttribute(name) + "'");
  value = static_cast<int>(number);
}
