#include "vtkMRMLVolumeSequenceNode.h"

#include "MeshSegErrors.h"
#include "vtkMRMLMeshNode.h"
#include "vtkMRMLMeshSegVolumeNode.h"
#include "vtkMeshSegScene.h"

#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkXMLDataElement.h>

#include <stdexcept>

vtkStandardNewMacro(vtkMRMLVolumeSequenceNode);

const char* vtkMRMLVolumeSequenceNode::KindName(Kind kind)
{
  return kind == Kind::Time ? "time" : "modality";
}

vtkMRMLVolumeSequenceNode::Kind vtkMRMLVolumeSequenceNode::KindFromName(const std::string& name)
{
  if (name == "time")
    return Kind::Time;
  if (name == "modality")
    return Kind::Modality;
  throw std::invalid_argument("Sequence kind must be 'time' or 'modality', got '" + name + "'");
}

void vtkMRMLVolumeSequenceNode::SetKind(Kind kind)
{
  if (kind == this->SequenceKind)
    return;
  this->SequenceKind = kind;
  this->Modified();
}

void vtkMRMLVolumeSequenceNode::CheckItem(int item, const char* what) const
{
  if (item < 0 || item >= this->GetNumberOfItems())
    throw std::out_of_range(std::string(what) + ": item " + std::to_string(item) + " is out of range (the sequence has " +
                            std::to_string(this->GetNumberOfItems()) + " items)");
}

void vtkMRMLVolumeSequenceNode::AddItem(vtkMRMLMeshSegVolumeNode* volume, const std::string& indexValue)
{
  if (!volume || !volume->HasImage())
    throw std::invalid_argument("AddItem: the volume is null or has no image");
  if (!this->Items.empty())
  {
    std::string difference;
    if (!this->Items.front().volume->HasSameGeometry(volume, &difference))
      throw meshseg::DataError("Volume '" + volume->GetName() + "' does not share the geometry of the sequence's first volume '" +
                               this->Items.front().volume->GetName() + "' (" + difference +
                               "); the volumes of a sequence must be registered to one voxel grid");
  }
  Item item;
  item.volume = volume;
  item.indexValue = indexValue;
  this->Items.push_back(std::move(item));
  this->Modified();
}

void vtkMRMLVolumeSequenceNode::RemoveItem(int item)
{
  this->CheckItem(item, "RemoveItem");
  this->Items.erase(this->Items.begin() + item);
  if (this->CurrentItem >= this->GetNumberOfItems())
    this->CurrentItem = std::max(0, this->GetNumberOfItems() - 1);
  this->Modified();
}

vtkMRMLMeshSegVolumeNode* vtkMRMLVolumeSequenceNode::GetVolume(int item) const
{
  this->CheckItem(item, "GetVolume");
  return this->Items[item].volume;
}

const std::string& vtkMRMLVolumeSequenceNode::GetIndexValue(int item) const
{
  this->CheckItem(item, "GetIndexValue");
  return this->Items[item].indexValue;
}

vtkMRMLMeshNode* vtkMRMLVolumeSequenceNode::GetMesh(int item) const
{
  this->CheckItem(item, "GetMesh");
  return this->Items[item].mesh;
}

void vtkMRMLVolumeSequenceNode::SetMesh(int item, vtkMRMLMeshNode* mesh)
{
  this->CheckItem(item, "SetMesh");
  if (this->Items[item].mesh == mesh)
    return;
  this->Items[item].mesh = mesh;
  this->Modified();
}

void vtkMRMLVolumeSequenceNode::SetCurrentItem(int item)
{
  this->CheckItem(item, "SetCurrentItem");
  if (item == this->CurrentItem)
    return;
  this->CurrentItem = item;
  this->InvokeCustomModifiedEvent(CurrentItemChangedEvent);
  this->Modified();
}

std::vector<std::string> vtkMRMLVolumeSequenceNode::GetReferencedNodeIDs() const
{
  std::vector<std::string> ids;
  for (const Item& item : this->Items)
  {
    ids.push_back(item.volume ? item.volume->GetID() : item.volumeID);
    if (item.mesh || !item.meshID.empty())
      ids.push_back(item.mesh ? item.mesh->GetID() : item.meshID);
  }
  return ids;
}

void vtkMRMLVolumeSequenceNode::UpdateReferenceID(const std::string& oldID, const std::string& newID)
{
  for (Item& item : this->Items)
  {
    if (item.volumeID == oldID)
      item.volumeID = newID;
    if (item.meshID == oldID)
      item.meshID = newID;
  }
}

void vtkMRMLVolumeSequenceNode::ResolveReferences(vtkMeshSegScene* scene)
{
  std::vector<Item> resolved = this->Items;
  for (Item& item : resolved)
  {
    if (!item.volume)
    {
      item.volume = vtkMRMLMeshSegVolumeNode::SafeDownCast(scene->GetNodeByID(item.volumeID));
      if (!item.volume)
        throw meshseg::DataError("Sequence '" + this->GetName() + "' refers to missing volume '" + item.volumeID + "'");
    }
    if (!item.mesh && !item.meshID.empty())
    {
      item.mesh = vtkMRMLMeshNode::SafeDownCast(scene->GetNodeByID(item.meshID));
      if (!item.mesh)
        throw meshseg::DataError("Sequence '" + this->GetName() + "' refers to missing mesh '" + item.meshID + "'");
    }
    std::string difference;
    if (!resolved.front().volume->HasSameGeometry(item.volume, &difference))
      throw meshseg::DataError("Sequence '" + this->GetName() + "': volume '" + item.volume->GetName() +
                               "' does not share the first volume's geometry (" + difference + ")");
  }
  for (Item& item : resolved)
  {
    item.volumeID.clear();
    item.meshID.clear();
  }
  this->Items = std::move(resolved);
}

void vtkMRMLVolumeSequenceNode::WriteXML(vtkXMLDataElement* element, const MeshSegSceneFileContext& context) const
{
  this->Superclass::WriteXML(element, context);
  element->SetAttribute("kind", KindName(this->SequenceKind));
  element->SetIntAttribute("currentItem", this->CurrentItem);
  for (const Item& item : this->Items)
  {
    vtkNew<vtkXMLDataElement> itemElement;
    itemElement->SetName("Item");
    itemElement->SetAttribute("volumeID", item.volume->GetID().c_str());
    if (item.mesh)
      itemElement->SetAttribute("meshID", item.mesh->GetID().c_str());
    itemElement->SetAttribute("indexValue", item.indexValue.c_str());
    element->AddNestedElement(itemElement);
  }
}

void vtkMRMLVolumeSequenceNode::ReadXML(const vtkXMLDataElement* constElement, const MeshSegSceneFileContext& context)
{
  auto* element = const_cast<vtkXMLDataElement*>(constElement);
  const char* kind = element->GetAttribute("kind");
  Kind parsedKind;
  try
  {
    parsedKind = KindFromName(kind ? kind : "");
  }
  catch (const std::invalid_argument& error)
  {
    throw meshseg::DataError(std::string("Sequence element: ") + error.what());
  }
  std::vector<Item> items;
  for (int i = 0; i < element->GetNumberOfNestedElements(); ++i)
  {
    vtkXMLDataElement* itemElement = element->GetNestedElement(i);
    const char* volumeID = itemElement->GetAttribute("volumeID");
    if (std::string(itemElement->GetName()) != "Item" || !volumeID)
      throw meshseg::DataError("Sequence element: an item has no volumeID");
    Item item;
    item.volumeID = volumeID;
    const char* meshID = itemElement->GetAttribute("meshID");
    item.meshID = meshID ? meshID : "";
    const char* indexValue = itemElement->GetAttribute("indexValue");
    item.indexValue = indexValue ? indexValue : "";
    items.push_back(std::move(item));
  }
  int currentItem = 0;
  ReadNumberAttribute(element, "currentItem", currentItem);
  if (items.empty() || currentItem < 0 || currentItem >= static_cast<int>(items.size()))
    throw meshseg::DataError("Sequence element: no items, or the current item is out of range");
  this->Superclass::ReadXML(element, context);
  this->SequenceKind = parsedKind;
  this->Items = std::move(items);
  this->CurrentItem = currentItem;
}
