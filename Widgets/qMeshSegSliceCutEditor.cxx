#include "qMeshSegSliceCutEditor.h"

#include "qMeshSegEditSettings.h"
#include "vtkMRMLEdgeMapNode.h"
#include "vtkMRMLMeshDisplayNode.h"
#include "vtkMRMLMeshNode.h"
#include "vtkMRMLMeshSegVolumeNode.h"
#include "vtkMRMLVolumeSequenceNode.h"
#include "vtkMeshSegScene.h"
#include "vtkSlicerMeshSegmentationLogic.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QTimer>
#include <QWheelEvent>
#include <QWidget>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>

namespace {

using Vec3 = meshseg::Vec3;

vtkSmartPointer<vtkActor> MakeOverlay(const double colour[3], double lineWidth, double pointSize)
{
  auto actor = vtkSmartPointer<vtkActor>::New();
  vtkNew<vtkPolyDataMapper> mapper;
  vtkNew<vtkPolyData> empty;
  mapper->SetInputData(empty);
  mapper->ScalarVisibilityOff();
  actor->SetMapper(mapper);
  vtkProperty* property = actor->GetProperty();
  property->SetColor(colour[0], colour[1], colour[2]);
  property->SetLineWidth(static_cast<float>(lineWidth));
  property->SetPointSize(static_cast<float>(pointSize));
  property->LightingOff(); // flat colours: what the user (and the screenshot test) sees is the colour
  actor->PickableOff();
  actor->VisibilityOff();
  return actor;
}

void SetPolyData(vtkActor* actor, vtkPolyData* data)
{
  vtkPolyDataMapper::SafeDownCast(actor->GetMapper())->SetInputData(data);
  actor->SetVisibility(data->GetNumberOfCells() > 0);
}

/// The cut's polylines, projected onto the plane n . p = offset, as VTK lines.
void AppendCut(const meshseg::SliceCut& cut, const Vec3& n, double offset, vtkPoints* points, vtkCellArray* lines)
{
  for (const meshseg::CutPolyline& polyline : cut.polylines)
  {
    const vtkIdType first = points->GetNumberOfPoints();
    int p = polyline.first;
    for (int i = 0; i < polyline.size; ++i, p = cut.points[p].next)
    {
      const Vec3 q = cut.points[p].position - n * ((n | cut.points[p].position) - offset);
      points->InsertNextPoint(q[0], q[1], q[2]);
    }
    const vtkIdType count = points->GetNumberOfPoints() - first;
    lines->InsertNextCell(count + (polyline.closed ? 1 : 0));
    for (vtkIdType i = 0; i < count; ++i)
      lines->InsertCellPoint(first + i);
    if (polyline.closed)
      lines->InsertCellPoint(first);
  }
}

/// The plane of slice \p index along \p axis of the volume: its unit normal (the axis' direction)
/// into \p normal, and its offset n . p.
double SlicePlane(vtkMRMLMeshSegVolumeNode& volume, int axis, int index, Vec3& normal)
{
  const auto d = volume.GetDirection();
  normal = Vec3(d[0][axis], d[1][axis], d[2][axis]);
  vtkMRMLMeshSegVolumeNode::Vector3 at{ 0, 0, 0 };
  at[axis] = index;
  const auto p = volume.IndexToPhysical(at);
  return normal[0] * p[0] + normal[1] * p[1] + normal[2] * p[2];
}

} // namespace

struct qMeshSegSliceCutEditor::SegmentCutter
{
  std::string nodeID;
  unsigned long pointsVersion = 0;
  int axis = -1;
  std::shared_ptr<const meshseg::SurfaceMesh> mesh; // the cutter refers to it
  std::unique_ptr<meshseg::SliceCutter> cutter;
};

qMeshSegSliceCutEditor::qMeshSegSliceCutEditor(vtkSlicerMeshSegmentationLogic* logic, qMeshSegEditSettings* settings,
                                               qMeshSegSliceViewHooks hooks, QObject* parent)
  : QObject(parent)
  , Logic(logic)
  , Settings(settings)
  , Hooks(std::move(hooks))
{
  this->NeighbourCuts = MakeOverlay(NeighbourCutColour, 1.5, 1);
  this->CurrentCut = MakeOverlay(CurrentCutColour, 2.5, 1);
  this->AreaCut = MakeOverlay(AreaColour, 4.0, 1);
  this->CentreMark = MakeOverlay(AreaColour, 1, 9);
  this->Edges = MakeOverlay(NeighbourCutColour, 1, 3);
  this->Edges->GetProperty()->SetColor(EdgeColour[0], EdgeColour[1], EdgeColour[2]);
  this->GuardMark = MakeOverlay(GuardColour, 2.0, 12);
  this->SegmentCuts = MakeOverlay(CurrentCutColour, 1.5, 1);
  this->OutlineMark = MakeOverlay(AreaColour, 2.0, 1);
  vtkPolyDataMapper::SafeDownCast(this->SegmentCuts->GetMapper())->ScalarVisibilityOn(); // each in its colour
  for (vtkActor* actor : { this->SegmentCuts.Get(), this->Edges.Get(), this->NeighbourCuts.Get(), this->CurrentCut.Get(),
                           this->AreaCut.Get(), this->CentreMark.Get(), this->GuardMark.Get(), this->OutlineMark.Get() })
    this->Hooks.renderer->AddActor(actor);
  this->Hooks.eventWidget->installEventFilter(this);

  this->FollowTimer = new QTimer(this);
  this->FollowTimer->setSingleShot(true);
  this->FollowTimer->setInterval(100);
  connect(this->FollowTimer, &QTimer::timeout, this, [this] {
    this->refresh();
    this->Hooks.renderNow();
  });
  connect(settings, &qMeshSegEditSettings::centreChanged, this, &qMeshSegSliceCutEditor::updatePreview);
  connect(settings, &qMeshSegEditSettings::kernelSizeChanged, this, &qMeshSegSliceCutEditor::updatePreview);
  connect(settings, &qMeshSegEditSettings::modeChanged, this, [this] {
    this->updatePreview();
  });
}

qMeshSegSliceCutEditor::~qMeshSegSliceCutEditor()
{
  this->cancelAll();
  for (vtkActor* actor : { this->SegmentCuts.Get(), this->Edges.Get(), this->NeighbourCuts.Get(), this->CurrentCut.Get(),
                           this->AreaCut.Get(), this->CentreMark.Get(), this->GuardMark.Get(), this->OutlineMark.Get() })
    this->Hooks.renderer->RemoveActor(actor);
}

void qMeshSegSliceCutEditor::setEnabled(bool enabled)
{
  if (!enabled)
    this->cancelAll();
  this->Enabled = enabled;
  if (enabled)
    this->scheduleFollow();
}

void qMeshSegSliceCutEditor::setEdgeOverlay(bool visible, bool byClass)
{
  this->ShowEdges = visible;
  this->EdgesByClass = byClass;
  this->EdgesShownFor = -1;
  this->scheduleFollow();
}

void qMeshSegSliceCutEditor::scheduleFollow()
{
  if (!this->FollowTimer->isActive())
    this->FollowTimer->start();
}

void qMeshSegSliceCutEditor::refresh()
{
  this->FollowTimer->stop();
  vtkMRMLMeshNode* meshNode = this->Logic->GetActiveMesh();
  vtkMRMLMeshSegVolumeNode* volume = this->Logic->GetActiveVolume();
  const int axis = this->Hooks.axis(), index = this->Hooks.sliceIndex();
  const vtkMRMLMeshDisplayNode* display = meshNode ? meshNode->GetDisplayNode() : nullptr;
  // The view may already show another volume than the logic edits on (its slice range then need
  // not fit): nothing is drawn until the logic follows.
  const bool fits = volume && index >= 0 && index < static_cast<int>(volume->GetDimensions()[axis]);
  if (this->Enabled && fits)
    this->drawSegmentCuts(meshNode, volume, axis, index);
  else
  {
    this->SegmentCuts->VisibilityOff();
    this->SegmentCutsDrawnFrom.clear(); // drawn again when shown again
  }
  if (!this->Enabled || !meshNode || !fits || (display && !display->GetVisibility2D()))
  {
    for (vtkActor* actor : { this->NeighbourCuts.Get(), this->CurrentCut.Get(), this->AreaCut.Get(), this->CentreMark.Get() })
      actor->VisibilityOff();
    if (!fits)
      this->GuardMark->VisibilityOff();
    this->updateEdgeOverlay();
    return;
  }
  try
  {
    this->drawCuts(meshNode, volume, axis, index);
  }
  catch (const std::exception& e)
  {
    // Never out of an event handler: the overlays go, the view keeps working.
    for (vtkActor* actor : { this->NeighbourCuts.Get(), this->CurrentCut.Get(), this->AreaCut.Get(), this->CentreMark.Get() })
      actor->VisibilityOff();
    emit this->message(QString("Cannot draw the cut: %1").arg(QString::fromUtf8(e.what())), false);
  }
  this->updateEdgeOverlay();
}

void qMeshSegSliceCutEditor::drawSegmentCuts(const vtkMRMLMeshNode* edited, vtkMRMLMeshSegVolumeNode* volume, int axis,
                                             int index)
{
  vtkMeshSegScene* scene = this->Logic->GetScene();
  std::set<const vtkMRMLMeshSegNode*> itemMeshes; // a 4D data set's meshes: only the edited one is drawn
  for (vtkMRMLMeshSegNode* node : scene->GetNodesByClass("vtkMRMLVolumeSequenceNode"))
  {
    auto* sequence = vtkMRMLVolumeSequenceNode::SafeDownCast(node);
    for (int item = 0; item < sequence->GetNumberOfItems(); ++item)
      itemMeshes.insert(sequence->GetMesh(item));
  }
  Vec3 n;
  const double offset = SlicePlane(*volume, axis, index, n);
  std::vector<vtkMRMLMeshNode*> segments;
  std::vector<unsigned long> drawnFrom{ static_cast<unsigned long>(axis), static_cast<unsigned long>(index),
                                        reinterpret_cast<uintptr_t>(edited), volume->GetMTime() };
  for (vtkMRMLMeshSegNode* node : scene->GetNodesByClass("vtkMRMLMeshNode"))
  {
    auto* mesh = vtkMRMLMeshNode::SafeDownCast(node);
    vtkMRMLMeshDisplayNode* display = mesh->GetDisplayNode();
    if (mesh == edited || itemMeshes.count(mesh) || (display && !display->GetVisibility2D()) || mesh->IsLocked())
      continue;
    segments.push_back(mesh);
    drawnFrom.insert(drawnFrom.end(), { reinterpret_cast<uintptr_t>(mesh), mesh->GetPointsVersion(),
                                        display ? display->GetMTime() : 0 });
  }
  if (drawnFrom == this->SegmentCutsDrawnFrom)
    return; // nothing they show changed
  this->SegmentCutsDrawnFrom = drawnFrom;
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(3);
  std::vector<std::unique_ptr<SegmentCutter>> kept;
  for (vtkMRMLMeshNode* mesh : segments)
  {
    const vtkMRMLMeshDisplayNode* display = mesh->GetDisplayNode();
    auto found = std::find_if(this->SegmentCutters.begin(), this->SegmentCutters.end(), [&](const auto& c) {
      return c && c->nodeID == mesh->GetID() && c->pointsVersion == mesh->GetPointsVersion() && c->axis == axis &&
             c->cutter->GetNormal() == n;
    });
    std::unique_ptr<SegmentCutter> cutter;
    if (found != this->SegmentCutters.end())
      cutter = std::move(*found);
    else
    {
      cutter = std::make_unique<SegmentCutter>();
      cutter->nodeID = mesh->GetID();
      cutter->pointsVersion = mesh->GetPointsVersion();
      cutter->axis = axis;
      cutter->mesh = mesh->ShareMesh();
      cutter->cutter = std::make_unique<meshseg::SliceCutter>(*cutter->mesh, n, volume->GetSpacing()[axis]);
    }
    const vtkIdType before = lines->GetNumberOfCells();
    AppendCut(cutter->cutter->Cut(offset), n, offset, points, lines);
    const std::array<double, 3> c = display ? display->GetColor() : std::array<double, 3>{ { 1.0, 0.3, 0.75 } };
    for (vtkIdType cell = before; cell < lines->GetNumberOfCells(); ++cell)
      colours->InsertNextTuple3(255.0 * c[0], 255.0 * c[1], 255.0 * c[2]);
    kept.push_back(std::move(cutter));
  }
  this->SegmentCutters = std::move(kept);
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetLines(lines);
  data->GetCellData()->SetScalars(colours);
  SetPolyData(this->SegmentCuts, data);
  double towards[3];
  this->Hooks.renderer->GetActiveCamera()->GetDirectionOfProjection(towards);
  const double nudge = 0.1 * volume->GetSpacing()[axis];
  this->SegmentCuts->SetPosition(-nudge * towards[0], -nudge * towards[1], -nudge * towards[2]);
}

void qMeshSegSliceCutEditor::drawCuts(vtkMRMLMeshNode* meshNode, vtkMRMLMeshSegVolumeNode* volume, int axis, int index)
{
  const int slices = static_cast<int>(volume->GetDimensions()[axis]);
  // The cut in the mesh's colour and opacity (default the thesis' pink, figure 5.9).
  if (const vtkMRMLMeshDisplayNode* display = meshNode->GetDisplayNode())
  {
    const auto& c = display->GetColor();
    this->CurrentCut->GetProperty()->SetColor(c[0], c[1], c[2]);
    for (vtkActor* actor : { this->CurrentCut.Get(), this->NeighbourCuts.Get() })
      actor->GetProperty()->SetOpacity(display->GetOpacity());
  }
  Vec3 n;
  const double offset = SlicePlane(*volume, axis, index, n);

  // Nudge the overlays towards the camera by a tenth of a voxel: on the image, never under it.
  double towards[3];
  this->Hooks.renderer->GetActiveCamera()->GetDirectionOfProjection(towards);
  const double nudge = 0.1 * volume->GetSpacing()[axis];
  for (vtkActor* actor : { this->Edges.Get(), this->NeighbourCuts.Get(), this->CurrentCut.Get(), this->AreaCut.Get(),
                           this->CentreMark.Get(), this->GuardMark.Get(), this->OutlineMark.Get() })
    actor->SetPosition(-nudge * towards[0], -nudge * towards[1], -nudge * towards[2]);

  const meshseg::SliceCut cut = this->Logic->CutSlice(axis, index);
  {
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> lines;
    AppendCut(cut, n, offset, points, lines);
    vtkNew<vtkPolyData> data;
    data->SetPoints(points);
    data->SetLines(lines);
    SetPolyData(this->CurrentCut, data);
  }
  {
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> lines;
    for (int s = index - NeighbourSlices; s <= index + NeighbourSlices; ++s)
      if (s != index && s >= 0 && s < slices)
        AppendCut(this->Logic->CutSlice(axis, s), n, offset, points, lines);
    vtkNew<vtkPolyData> data;
    data->SetPoints(points);
    data->SetLines(lines);
    SetPolyData(this->NeighbourCuts, data);
  }

  // The deformation area's part of the cut (figure 5.10): runs of cut points on edges that touch
  // an area vertex.
  {
    const meshseg::SurfaceMesh& mesh = meshNode->GetMesh();
    if (this->AreaMask.size() != mesh.n_vertices())
      this->setArea({}); // another mesh, or its vertices changed: the area's numbers no longer apply
    const std::vector<char>& inArea = this->AreaMask;
    auto touches = [&](const meshseg::CutPoint& point) {
      if (point.vertex >= 0)
        return inArea[static_cast<size_t>(point.vertex)] != 0;
      const auto heh = mesh.halfedge_handle(mesh.edge_handle(point.edge), 0);
      return inArea[static_cast<size_t>(mesh.to_vertex_handle(heh).idx())] ||
             inArea[static_cast<size_t>(mesh.from_vertex_handle(heh).idx())];
    };
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> lines;
    if (!this->Area.empty())
      for (const meshseg::CutPolyline& polyline : cut.polylines)
      {
        std::vector<vtkIdType> run;
        auto flush = [&] {
          if (run.size() >= 2)
            lines->InsertNextCell(static_cast<vtkIdType>(run.size()), run.data());
          run.clear();
        };
        int q = polyline.first;
        for (int i = 0; i <= polyline.size; ++i, q = cut.points[q].next)
        {
          if (q < 0)
            break;
          if (i == polyline.size && !polyline.closed)
            break;
          const meshseg::CutPoint& point = cut.points[q];
          if (!touches(point))
          {
            flush();
            continue;
          }
          const Vec3 r = point.position - n * ((n | point.position) - offset);
          run.push_back(points->InsertNextPoint(r[0], r[1], r[2]));
        }
        flush();
      }
    vtkNew<vtkPolyData> data;
    data->SetPoints(points);
    data->SetLines(lines);
    SetPolyData(this->AreaCut, data);
  }
  {
    const auto& centre = this->Settings->centre();
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> verts;
    if (centre && centre->axis == axis && centre->index == index && this->Settings->isDeformationMode() && !this->Dragging)
    {
      verts->InsertNextCell(1);
      verts->InsertCellPoint(points->InsertNextPoint(centre->position.data()));
    }
    vtkNew<vtkPolyData> data;
    data->SetPoints(points);
    data->SetVerts(verts);
    SetPolyData(this->CentreMark, data);
  }
}

bool qMeshSegSliceCutEditor::isGuardMarkShown() const
{
  return this->GuardMark->GetVisibility() != 0;
}

void qMeshSegSliceCutEditor::showGuardMark(const Vec3Array& stopped, const Vec3Array& dropped)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> verts, lines;
  const vtkIdType a = points->InsertNextPoint(stopped.data()), b = points->InsertNextPoint(dropped.data());
  verts->InsertNextCell(1);
  verts->InsertCellPoint(a);
  lines->InsertNextCell(2);
  lines->InsertCellPoint(a);
  lines->InsertCellPoint(b);
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetVerts(verts);
  data->SetLines(lines);
  SetPolyData(this->GuardMark, data);
}

void qMeshSegSliceCutEditor::hideGuardMark()
{
  this->GuardMark->VisibilityOff();
}

void qMeshSegSliceCutEditor::updateEdgeOverlay()
{
  vtkMRMLEdgeMapNode* map = this->Enabled && this->ShowEdges ? this->Logic->GetEdgeMap() : nullptr;
  vtkMRMLMeshSegVolumeNode* volume = this->Logic->GetActiveVolume();
  if (!map || !volume)
  {
    this->Edges->VisibilityOff();
    this->EdgesShownFor = -1;
    return;
  }
  const int axis = this->Hooks.axis(), index = this->Hooks.sliceIndex();
  if (this->EdgesShownFor == index && this->EdgesOf == map && this->EdgesVersion == map->GetMTime())
    return;
  this->EdgesShownFor = index;
  this->EdgesOf = map;
  this->EdgesVersion = map->GetMTime();
  const auto dims = volume->GetDimensions();
  const uint64_t nx = dims[0], ny = dims[1];
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> verts;
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(3);
  const auto& edges = map->GetEdges();
  auto add = [&](const vtkMRMLEdgeMapNode::EdgeVoxel& e) {
    const uint64_t i = e.voxel % nx, j = (e.voxel / nx) % ny, k = e.voxel / (nx * ny);
    const auto w = volume->IndexToPhysical({ double(i), double(j), double(k) });
    verts->InsertNextCell(1);
    verts->InsertCellPoint(points->InsertNextPoint(w[0], w[1], w[2]));
    if (this->EdgesByClass)
    {
      // A distinct hue per class (golden-ratio steps around the colour wheel).
      const double hue = std::fmod(e.edgeClass * 0.618033988749895, 1.0) * 6.0;
      const double f = hue - std::floor(hue);
      const unsigned char v = 255, lo = 60, up = static_cast<unsigned char>(60 + 195 * f),
                          down = static_cast<unsigned char>(255 - 195 * f);
      const unsigned char rgb[6][3] = { { v, up, lo }, { down, v, lo }, { lo, v, up },
                                        { lo, down, v }, { up, lo, v }, { v, lo, down } };
      colours->InsertNextTypedTuple(rgb[static_cast<int>(hue) % 6]);
    }
  };
  if (axis == 2)
  {
    // Voxels are sorted by linear index: slice k is one contiguous range.
    const uint64_t lo = uint64_t(index) * nx * ny, hi = lo + nx * ny;
    auto first = std::lower_bound(edges.begin(), edges.end(), lo, [](const auto& e, uint64_t v) { return e.voxel < v; });
    for (auto it = first; it != edges.end() && it->voxel < hi; ++it)
      add(*it);
  }
  else
    for (const auto& e : edges)
      if ((axis == 0 ? e.voxel % nx : (e.voxel / nx) % ny) == uint64_t(index))
        add(e);
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetVerts(verts);
  auto* mapper = vtkPolyDataMapper::SafeDownCast(this->Edges->GetMapper());
  if (this->EdgesByClass)
  {
    data->GetPointData()->SetScalars(colours);
    mapper->ScalarVisibilityOn();
    mapper->SetColorModeToDirectScalars();
  }
  else
    mapper->ScalarVisibilityOff();
  SetPolyData(this->Edges, data);
}

void qMeshSegSliceCutEditor::setArea(std::vector<int> area)
{
  // The mask is rebuilt here, not on every mouse move: a drag's area is fixed at the press.
  vtkMRMLMeshNode* mesh = this->Logic->GetActiveMesh();
  this->AreaMask.assign(mesh ? mesh->GetMesh().n_vertices() : 0, 0);
  for (int v : area)
    if (v >= 0 && static_cast<size_t>(v) < this->AreaMask.size())
      this->AreaMask[static_cast<size_t>(v)] = 1;
  this->Area = std::move(area);
  emit this->areaChanged(this->Area);
}

void qMeshSegSliceCutEditor::updatePreview()
{
  const auto& centre = this->Settings->centre();
  std::vector<int> area;
  if (!this->Dragging && centre && this->Settings->isDeformationMode() && centre->axis == this->Hooks.axis() &&
      centre->index == this->Hooks.sliceIndex() && this->Logic->GetActiveMesh() && this->Enabled)
  {
    try
    {
      const auto preview = this->Logic->PreviewDragArea(centre->axis, centre->index,
                                                        Vec3(centre->position[0], centre->position[1], centre->position[2]),
                                                        this->Settings->deformationSettings());
      area = preview.vertices;
    }
    catch (const std::exception&)
    {
      area.clear(); // the mesh moved away from the centre: no area to show
    }
  }
  if (this->Dragging)
    return;
  // Only a view whose area or centre mark changes renders (a centre cleared after a drop used to
  // render all three slice views on the GUI thread, 50 ms in software rendering).
  const bool markShown = this->CentreMark->GetVisibility() != 0;
  const bool areaChanged = area != this->Area;
  if (areaChanged)
    this->setArea(std::move(area));
  this->refresh();
  if (areaChanged || markShown || this->CentreMark->GetVisibility())
    this->Hooks.renderNow();
}

bool qMeshSegSliceCutEditor::pressDeformation(const QPoint& pixel, bool right)
{
  double world[3];
  if (!this->Hooks.displayToSlice(pixel, world))
    return false;
  const int axis = this->Hooks.axis(), index = this->Hooks.sliceIndex();
  const meshseg::DeformationSettings settings = this->Settings->deformationSettings();
  try
  {
    if (!right)
    {
      // A left drag draws an outline; a left click (no drag) sets the centre (sec. 5.4.3: the cut
      // point nearest to the click, the area shown), and says why when it cannot.
      this->DrawingOutline = true;
      this->Outline = { { world[0], world[1], world[2] } };
      this->PressMessage.clear();
      try
      {
        const auto preview = this->Logic->PreviewDragArea(axis, index, Vec3(world[0], world[1], world[2]), settings);
        this->Settings->setCentre(axis, index, { preview.centre[0], preview.centre[1], preview.centre[2] });
      }
      catch (const std::exception& e)
      {
        this->PressMessage = QString::fromUtf8(e.what());
      }
      return true;
    }
    // The right press starts the drag at the clicked centre (or at the cut point under the mouse).
    const auto& centre = this->Settings->centre();
    const Vec3 press = centre && centre->axis == axis && centre->index == index
                         ? Vec3(centre->position[0], centre->position[1], centre->position[2])
                         : Vec3(world[0], world[1], world[2]);
    this->hideGuardMark();
    this->Logic->BeginDrag(axis, index, press, settings);
    this->Dragging = true;
    this->DragCentre = { press[0], press[1], press[2] };
    this->LastDrop = this->DragCentre;
    this->setArea(this->Logic->GetDragArea());
    this->refresh();
    this->Hooks.renderNow();
    return true;
  }
  catch (const std::exception& e)
  {
    emit this->message(QString::fromUtf8(e.what()), false);
    return false;
  }
}

void qMeshSegSliceCutEditor::finishDrag()
{
  QString label;
  double scaledBack = 1.0;
  try
  {
    if (this->Dragging)
    {
      this->Dragging = false;
      const auto result = this->Logic->EndDrag();
      label = QString::fromStdString(result.label);
      this->setArea({});
      this->Settings->clearCentre(); // the centre has moved with the mesh: the next drag is clicked anew
      if (result.selfIntersectionsPrevented && result.scaledTo < 1.0)
      {
        // Where the mesh stopped (the centre moved by the kept share of the drag) and where the
        // user dropped: a drop that does not follow the mouse is explained, not a mystery.
        const Vec3Array& c = this->DragCentre;
        const Vec3Array& d = this->LastDrop;
        const Vec3Array stopped{ c[0] + result.scaledTo * (d[0] - c[0]), c[1] + result.scaledTo * (d[1] - c[1]),
                                 c[2] + result.scaledTo * (d[2] - c[2]) };
        this->showGuardMark(stopped, d);
        scaledBack = result.scaledTo;
      }
    }
    else if (this->Transforming)
    {
      this->Transforming = false;
      label = QString::fromStdString(this->Logic->EndTransform());
    }
  }
  catch (const std::exception& e)
  {
    this->cancelAll();
    emit this->message(QString::fromUtf8(e.what()), true);
  }
  this->setArea({});
  this->refresh();
  emit this->operationFinished(label);
  if (scaledBack < 1.0)
    emit this->guardScaledBack(scaledBack); // after the step's label: the panel adds why
}

void qMeshSegSliceCutEditor::showOutline()
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(static_cast<vtkIdType>(this->Outline.size()));
  for (const Vec3Array& p : this->Outline)
    lines->InsertCellPoint(points->InsertNextPoint(p.data()));
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetLines(lines);
  SetPolyData(this->OutlineMark, data);
}

void qMeshSegSliceCutEditor::finishOutline()
{
  const bool clicked = this->ClickingOutline;
  this->DrawingOutline = this->ClickingOutline = false;
  const std::vector<Vec3Array> drawn = std::move(this->Outline);
  this->Outline.clear();
  this->OutlineMark->VisibilityOff();
  vtkMRMLMeshSegVolumeNode* volume = this->Logic->GetActiveVolume();
  const int axis = this->Hooks.axis(), index = this->Hooks.sliceIndex();
  double length = 0.0;
  for (size_t i = 1; i < drawn.size(); ++i)
    length += std::sqrt(vtkMath::Distance2BetweenPoints(drawn[i - 1].data(), drawn[i].data()));
  const auto spacing = volume ? volume->GetSpacing() : vtkMRMLMeshSegVolumeNode::Vector3{ 1.0, 1.0, 1.0 };
  const double voxel = *std::min_element(spacing.begin(), spacing.end());
  if (!volume || drawn.size() < (clicked ? 2u : 3u) || length < OutlineMinimumVoxels * voxel)
  {
    // A click: the centre was set at the press (or the press says why not).
    if (clicked)
      emit this->message("An outline needs two points or more, 3 voxels long: shift+click them, then Enter", false);
    else if (!this->PressMessage.isEmpty())
      emit this->message(this->PressMessage, false);
    this->Hooks.renderNow();
    return;
  }
  // Closed when it ends near where it began: a drawn line within 3 voxels or a sixth of its
  // length, a clicked one when its last click is within 3 voxels of its first.
  const double gap = std::sqrt(vtkMath::Distance2BetweenPoints(drawn.front().data(), drawn.back().data()));
  const bool closed = gap < (clicked ? 3.0 * voxel : std::max(3.0 * voxel, length / 6.0));
  std::vector<Vec3> points;
  for (const Vec3Array& p : drawn)
    points.emplace_back(p[0], p[1], p[2]);
  QString label;
  double scaledTo = 1.0;
  try
  {
    const auto result = this->Logic->DeformToOutline(axis, index, points, closed);
    label = QString::fromStdString(result.label);
    if (result.selfIntersectionsPrevented && result.scaledTo < 1.0)
      scaledTo = result.scaledTo;
    if (label.isEmpty())
      emit this->message("The outline moves nothing: the cut already follows it", false);
  }
  catch (const std::exception& e)
  {
    emit this->message(QString("Outline: %1").arg(QString::fromUtf8(e.what())), true);
  }
  this->Settings->clearCentre();
  this->setArea({});
  this->refresh();
  emit this->operationFinished(label);
  if (scaledTo < 1.0)
    emit this->guardScaledBack(scaledTo);
}

void qMeshSegSliceCutEditor::cancelAll()
{
  if (this->DrawingOutline || this->ClickingOutline)
  {
    this->DrawingOutline = this->ClickingOutline = false;
    this->Outline.clear();
    this->OutlineMark->VisibilityOff();
  }
  if (this->Dragging)
    this->Logic->CancelDrag();
  if (this->Transforming)
    this->Logic->CancelTransform();
  const bool was = this->Dragging || this->Transforming;
  this->Dragging = this->Transforming = false;
  if (was)
    emit this->operationFinished(QString());
}

bool qMeshSegSliceCutEditor::eventFilter(QObject* watched, QEvent* event)
{
  if (watched != this->Hooks.eventWidget || !this->Enabled)
    return false;
  // Placing a start sphere needs only the view's volume (a bare start has no mesh yet).
  if (this->Settings->isPlacingSphere() && !this->isDragging())
  {
    if (event->type() == QEvent::MouseButtonPress && static_cast<QMouseEvent*>(event)->button() == Qt::LeftButton &&
        !(static_cast<QMouseEvent*>(event)->modifiers() & Qt::ControlModifier))
    {
      double world[3];
      if (this->Hooks.displayToSlice(static_cast<QMouseEvent*>(event)->pos(), world))
        emit this->sphereRequested(world[0], world[1], world[2]);
      else
        emit this->message("Open a volume first: the start sphere is placed on its slice", true);
      return true;
    }
    if (event->type() == QEvent::KeyPress && static_cast<QKeyEvent*>(event)->key() == Qt::Key_Escape)
    {
      this->Settings->setPlacingSphere(false);
      emit this->message("Placing the start sphere: stopped", false);
      return true;
    }
  }
  if (this->Settings->isGrowing() && !this->isDragging())
  {
    if (event->type() == QEvent::MouseButtonPress && static_cast<QMouseEvent*>(event)->button() == Qt::LeftButton &&
        !(static_cast<QMouseEvent*>(event)->modifiers() & Qt::ControlModifier))
    {
      double world[3];
      if (this->Hooks.displayToSlice(static_cast<QMouseEvent*>(event)->pos(), world))
        emit this->growRequested(world[0], world[1], world[2]);
      else
        emit this->message("Open a volume first: the start is grown from its image", true);
      return true;
    }
    if (event->type() == QEvent::KeyPress && static_cast<QKeyEvent*>(event)->key() == Qt::Key_Escape)
    {
      this->Settings->setGrowing(false);
      emit this->message("Grow from click: stopped", false);
      return true;
    }
  }
  if (!this->Logic->GetActiveVolume())
    return false;
  switch (event->type())
  {
    case QEvent::MouseButtonPress:
    {
      auto* mouse = static_cast<QMouseEvent*>(event);
      if (this->isDragging())
        return true;
      if (mouse->modifiers() & Qt::ControlModifier)
        return false; // ctrl + click: the host's crosshair
      if (!this->Logic->GetActiveMesh())
        return false;
      if (this->Settings->isDeformationMode() && mouse->button() == Qt::LeftButton &&
          (mouse->modifiers() & Qt::ShiftModifier))
      {
        // Shift+clicks lay an outline point by point; Enter ends it.
        double world[3];
        if (this->Hooks.displayToSlice(mouse->pos(), world))
        {
          this->ClickingOutline = true;
          this->Outline.push_back({ world[0], world[1], world[2] });
          this->showOutline();
          this->Hooks.renderNow();
        }
        return true;
      }
      if (this->Settings->isDeformationMode() && (mouse->button() == Qt::LeftButton || mouse->button() == Qt::RightButton))
        return this->pressDeformation(mouse->pos(), mouse->button() == Qt::RightButton) || mouse->button() == Qt::RightButton;
      if (this->Settings->isTransformMode() && mouse->button() == Qt::RightButton)
      {
        double world[3];
        vtkMRMLMeshSegVolumeNode* volume = this->Logic->GetActiveVolume();
        const auto d = volume->GetDirection();
        const int axis = this->Hooks.axis();
        if (!this->Hooks.displayToSlice(mouse->pos(), world))
          return true;
        try
        {
          this->Logic->BeginTransform(this->Settings->transformName(), Vec3(world[0], world[1], world[2]),
                                      Vec3(d[0][axis], d[1][axis], d[2][axis]));
          this->Transforming = true;
        }
        catch (const std::exception& e)
        {
          emit this->message(QString::fromUtf8(e.what()), true);
        }
        return true;
      }
      return false;
    }
    case QEvent::MouseMove:
    {
      auto* mouse = static_cast<QMouseEvent*>(event);
      if (this->DrawingOutline && (mouse->buttons() & Qt::LeftButton))
      {
        double at[3];
        vtkMRMLMeshSegVolumeNode* volume = this->Logic->GetActiveVolume();
        const auto spacing = volume->GetSpacing();
        const double step = 0.5 * *std::min_element(spacing.begin(), spacing.end());
        if (this->Hooks.displayToSlice(mouse->pos(), at) &&
            vtkMath::Distance2BetweenPoints(at, this->Outline.back().data()) >= step * step)
        {
          this->Outline.push_back({ at[0], at[1], at[2] });
          this->showOutline();
          this->Hooks.renderNow();
        }
        return true;
      }
      if (!this->isDragging())
        return false;
      double world[3];
      if (!this->Hooks.displayToSlice(mouse->pos(), world))
        return true;
      try
      {
        if (this->Dragging)
        {
          this->Logic->UpdateDrag(Vec3(world[0], world[1], world[2]));
          this->LastDrop = { world[0], world[1], world[2] };
        }
        else
          this->Logic->UpdateTransform(Vec3(world[0], world[1], world[2]));
      }
      catch (const std::invalid_argument&)
      {
        return true; // e.g. a scale factor <= 0: the mesh keeps its last valid state
      }
      this->refresh();
      this->Hooks.renderNow();
      emit this->meshMoved();
      return true;
    }
    case QEvent::MouseButtonRelease:
    {
      auto* mouse = static_cast<QMouseEvent*>(event);
      if (mouse->button() == Qt::RightButton && this->isDragging())
      {
        this->finishDrag();
        return true;
      }
      if (mouse->button() == Qt::LeftButton && this->DrawingOutline)
      {
        this->finishOutline();
        return true;
      }
      return this->isDragging();
    }
    case QEvent::Wheel:
    {
      auto* wheel = static_cast<QWheelEvent*>(event);
      if (!(wheel->modifiers() & Qt::ShiftModifier) || (wheel->modifiers() & Qt::ControlModifier))
        return false;
      // Some platforms turn shift+wheel into a horizontal wheel.
      const int delta = wheel->angleDelta().y() != 0 ? wheel->angleDelta().y() : wheel->angleDelta().x();
      if (!this->isDragging() && delta != 0)
        this->Settings->setKernelSize(this->Settings->kernelSize() + (delta > 0 ? 1.0 : -1.0) * std::max(1, std::abs(delta) / 120));
      return true;
    }
    case QEvent::KeyPress:
    {
      auto* key = static_cast<QKeyEvent*>(event);
      if ((key->key() == Qt::Key_Return || key->key() == Qt::Key_Enter) && this->ClickingOutline)
      {
        this->finishOutline();
        return true;
      }
      if (key->key() == Qt::Key_Escape && (this->isDragging() || this->DrawingOutline || this->ClickingOutline))
      {
        this->cancelAll();
        this->setArea({});
        this->refresh();
        this->Hooks.renderNow();
        return true;
      }
      return false;
    }
    default:
      return false;
  }
}
