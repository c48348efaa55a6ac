#include "vtkMRMLNode.h"

#include <vtkXMLDataElement.h>

void vtkMRMLNode::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ID: " << this->ID << "\n" << indent << "Name: " << this->Name << "\n";
}

void vtkMRMLNode::SetName(const std::string& name)
{
  if (name == this->Name)
    return;
  this->Name = name;
  this->Modified();
}

bool vtkMRMLNode::StartModify()
{
  const bool previous = this->ModifiedEventsDisabled;
  this->ModifiedEventsDisabled = true;
  return previous;
}

void vtkMRMLNode::EndModify(bool previouslyDisabled)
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

void vtkMRMLNode::Modified()
{
  if (this->ModifiedEventsDisabled)
  {
    this->ModifiedEventPending = true;
    return;
  }
  this->Superclass::Modified();
}

void vtkMRMLNode::InvokeCustomModifiedEvent(unsigned long eventId)
{
  if (this->ModifiedEventsDisabled)
  {
    this->PendingCustomEvents.insert(eventId);
    return;
  }
  this->InvokeEvent(eventId, this);
}

void vtkMRMLNode::WriteXML(vtkXMLDataElement* element, const MeshSegSceneFileContext&) const
{
  element->SetAttribute("id", this->ID.c_str());
  element->SetAttribute("name", this->Name.c_str());
}

void vtkMRMLNode::ReadXML(const vtkXMLDataElement* element, const MeshSegSceneFileContext&)
{
  const char* name = const_cast<vtkXMLDataElement*>(element)->GetAttribute("name");
  this->Name = name ? name : "";
}
