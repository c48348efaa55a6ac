#include "qMeshSegThreeDEditor.h"

#include "MeshSegTransforms.h"
#include "qMeshSegEditSettings.h"
#include "vtkMRMLMeshNode.h"
#include "vtkSlicerMeshSegmentationLogic.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QWidget>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellPicker.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <cmath>
#include <limits>

namespace {

vtkSmartPointer<vtkActor> MakeHighlight(const double colour[3], double pointSize)
{
  auto actor = vtkSmartPointer<vtkActor>::New();
  vtkNew<vtkPolyDataMapper> mapper;
  vtkNew<vtkPolyData> empty;
  mapper->SetInputData(empty);
  mapper->ScalarVisibilityOff();
  // Drawn over the mesh surface they lie on.
  mapper->SetResolveCoincidentTopologyToPolygonOffset();
  mapper->SetRelativeCoincidentTopologyPolygonOffsetParameters(-2, -2);
  mapper->SetRelativeCoincidentTopologyPointOffsetParameter(-4);
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
  actor->GetProperty()->SetPointSize(static_cast<float>(pointSize));
  actor->GetProperty()->SetRenderPointsAsSpheres(true);
  actor->PickableOff();
  actor->VisibilityOff();
  return actor;
}

} // namespace

qMeshSegThreeDEditor::qMeshSegThreeDEditor(vtkSlicerMeshSegmentationLogic* logic, qMeshSegEditSettings* settings,
                                           QWidget* eventWidget, vtkRenderer* renderer, std::function<void()> renderNow,
                                           QObject* parent)
  : QObject(parent)
  , Logic(logic)
  , Settings(settings)
  , EventWidget(eventWidget)
  , Renderer(renderer)
  , RenderNow(std::move(renderNow))
{
  this->Picker = vtkSmartPointer<vtkCellPicker>::New();
  this->Picker->SetTolerance(0.0005);
  this->MarkedFaces = MakeHighlight(MarkColour, 1);
  this->MarkedFaces->GetProperty()->LightingOff();
  const double white[3] = { 1, 1, 1 };
  this->InterpolationVertex = MakeHighlight(white, 12);
  const double yellow[3] = { 1, 1, 0 };
  this->AreaVertices = MakeHighlight(yellow, 4);
  for (vtkActor* actor : { this->MarkedFaces.Get(), this->AreaVertices.Get(), this->InterpolationVertex.Get() })
    this->Renderer->AddActor(actor);
  eventWidget->installEventFilter(this);
  connect(settings, &qMeshSegEditSettings::marksChanged, this, [this] {
    this->refresh();
    this->RenderNow();
  });
}

qMeshSegThreeDEditor::~qMeshSegThreeDEditor()
{
  if (this->Transforming)
    this->Logic->CancelTransform();
  for (vtkActor* actor : { this->MarkedFaces.Get(), this->AreaVertices.Get(), this->InterpolationVertex.Get() })
    this->Renderer->RemoveActor(actor);
}

void qMeshSegThreeDEditor::setEnabled(bool enabled)
{
  if (!enabled && this->Transforming)
  {
    this->Logic->CancelTransform();
    this->Transforming = false;
    emit this->operationFinished(QString());
  }
  this->Enabled = enabled;
}

void qMeshSegThreeDEditor::setArea(const std::vector<int>& vertices)
{
  this->Area = vertices;
  this->refresh();
}

void qMeshSegThreeDEditor::refresh()
{
  vtkMRMLMeshNode* node = this->Logic->GetActiveMesh();
  if (!node || !this->Enabled)
  {
    for (vtkActor* actor : { this->MarkedFaces.Get(), this->AreaVertices.Get(), this->InterpolationVertex.Get() })
      actor->VisibilityOff();
    return;
  }
  // The highlights share the mesh's rendering points (point i is vertex i, updated in place with
  // the mesh): a drag moves them without a rebuild here; only the marks and the area make cells.
  const meshseg::SurfaceMesh& mesh = node->GetMesh();
  vtkPoints* points = node->GetPolyData()->GetPoints();
  {
    vtkNew<vtkCellArray> triangles;
    for (int f : this->Settings->markedFaces())
    {
      if (f < 0 || static_cast<size_t>(f) >= mesh.n_faces())
        continue;
      triangles->InsertNextCell(3);
      for (const auto vh : mesh.fv_range(mesh.face_handle(f)))
        triangles->InsertCellPoint(vh.idx());
    }
    vtkNew<vtkPolyData> data;
    data->SetPoints(points);
    data->SetPolys(triangles);
    vtkPolyDataMapper::SafeDownCast(this->MarkedFaces->GetMapper())->SetInputData(data);
    this->MarkedFaces->SetVisibility(triangles->GetNumberOfCells() > 0);
  }
  auto pointsActor = [&](vtkActor* actor, const std::vector<int>& vertices) {
    vtkNew<vtkCellArray> verts;
    for (int v : vertices)
      if (v >= 0 && static_cast<size_t>(v) < mesh.n_vertices())
      {
        verts->InsertNextCell(1);
        verts->InsertCellPoint(v);
      }
    vtkNew<vtkPolyData> data;
    data->SetPoints(points);
    data->SetVerts(verts);
    vtkPolyDataMapper::SafeDownCast(actor->GetMapper())->SetInputData(data);
    actor->SetVisibility(verts->GetNumberOfCells() > 0);
  };
  pointsActor(this->AreaVertices, this->Area);
  pointsActor(this->InterpolationVertex, { this->Settings->interpolationVertex() });
}

bool qMeshSegThreeDEditor::pick(const QPoint& pixel, int& face, int& vertex) const
{
  face = vertex = -1;
  vtkMRMLMeshNode* node = this->Logic->GetActiveMesh();
  if (!node)
    return false;
  const double ratio = this->EventWidget->devicePixelRatioF();
  if (!this->Picker->Pick(pixel.x() * ratio, (this->EventWidget->height() - pixel.y()) * ratio, 0, this->Renderer))
    return false;
  if (this->Picker->GetDataSet() != node->GetPolyData())
    return false; // a slice plane or another mesh
  face = static_cast<int>(this->Picker->GetCellId());
  const meshseg::SurfaceMesh& mesh = node->GetMesh();
  if (face < 0 || static_cast<size_t>(face) >= mesh.n_faces())
  {
    face = -1;
    return false;
  }
  double at[3];
  this->Picker->GetPickPosition(at);
  double best = std::numeric_limits<double>::max();
  for (const auto vh : mesh.fv_range(mesh.face_handle(face)))
  {
    const auto& p = mesh.point(vh);
    const double d = (p[0] - at[0]) * (p[0] - at[0]) + (p[1] - at[1]) * (p[1] - at[1]) + (p[2] - at[2]) * (p[2] - at[2]);
    if (d < best)
    {
      best = d;
      vertex = vh.idx();
    }
  }
  return true;
}

bool qMeshSegThreeDEditor::pointOnViewPlane(const QPoint& pixel, double world[3], double normal[3]) const
{
  // The plane through the mesh centre that faces the camera.
  const double ratio = this->EventWidget->devicePixelRatioF();
  const double x = pixel.x() * ratio, y = (this->EventWidget->height() - pixel.y()) * ratio;
  double ends[2][4];
  for (int e = 0; e < 2; ++e)
  {
    this->Renderer->SetDisplayPoint(x, y, e);
    this->Renderer->DisplayToWorld();
    this->Renderer->GetWorldPoint(ends[e]);
    for (int i = 0; i < 3; ++i)
      ends[e][i] /= ends[e][3];
  }
  double ray[3], along = 0.0, offset = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    ray[i] = ends[1][i] - ends[0][i];
    along += normal[i] * ray[i];
    offset += normal[i] * (this->TransformCentre[i] - ends[0][i]);
  }
  if (std::abs(along) < 1e-12)
    return false;
  for (int i = 0; i < 3; ++i)
    world[i] = ends[0][i] + offset / along * ray[i];
  return true;
}

bool qMeshSegThreeDEditor::eventFilter(QObject* watched, QEvent* event)
{
  if (watched != this->EventWidget || !this->Enabled)
    return false;
  switch (event->type())
  {
    case QEvent::KeyPress:
    case QEvent::KeyRelease:
    {
      auto* key = static_cast<QKeyEvent*>(event);
      if (key->key() == Qt::Key_I && !key->isAutoRepeat())
        this->HoldingI = event->type() == QEvent::KeyPress;
      return false;
    }
    case QEvent::MouseButtonPress:
    {
      auto* mouse = static_cast<QMouseEvent*>(event);
      vtkMRMLMeshNode* node = this->Logic->GetActiveMesh();
      if (mouse->button() == Qt::LeftButton)
      {
        this->LeftDown = true;
        this->LeftPress = mouse->pos();
        return false; // the camera style rotates on a drag
      }
      if (mouse->button() == Qt::RightButton && this->Settings->isTransformMode() && node)
      {
        const meshseg::Vec3 centre = meshseg::MeshCentre(node->GetMesh());
        double direction[3], world[3];
        this->Renderer->GetActiveCamera()->GetDirectionOfProjection(direction);
        for (int i = 0; i < 3; ++i)
        {
          this->TransformCentre[i] = centre[i];
          this->TransformNormal[i] = direction[i];
        }
        if (!this->pointOnViewPlane(mouse->pos(), world, this->TransformNormal))
          return true;
        try
        {
          this->Logic->BeginTransform(this->Settings->transformName(), meshseg::Vec3(world[0], world[1], world[2]),
                                      meshseg::Vec3(direction[0], direction[1], direction[2]));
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
      if (!this->Transforming)
        return false;
      auto* mouse = static_cast<QMouseEvent*>(event);
      double world[3];
      if (this->pointOnViewPlane(mouse->pos(), world, this->TransformNormal))
        try
        {
          this->Logic->UpdateTransform(meshseg::Vec3(world[0], world[1], world[2]));
          this->RenderNow(); // the highlights share the mesh's points: no refresh needed
          emit this->meshMoved();
        }
        catch (const std::invalid_argument&)
        {
          // a scale factor <= 0: the mesh keeps its last valid state
        }
      return true;
    }
    case QEvent::MouseButtonRelease:
    {
      auto* mouse = static_cast<QMouseEvent*>(event);
      if (mouse->button() == Qt::RightButton && this->Transforming)
      {
        this->Transforming = false;
        QString label;
        try
        {
          label = QString::fromStdString(this->Logic->EndTransform());
        }
        catch (const std::exception& e)
        {
          emit this->message(QString::fromUtf8(e.what()), true);
        }
        emit this->operationFinished(label);
        return true;
      }
      if (mouse->button() == Qt::LeftButton && this->LeftDown)
      {
        this->LeftDown = false;
        if ((mouse->pos() - this->LeftPress).manhattanLength() <= 3)
        {
          int face = -1, vertex = -1;
          if (this->pick(mouse->pos(), face, vertex))
          {
            if (this->HoldingI)
              this->Settings->setInterpolationVertex(vertex);
            else
              this->Settings->toggleFace(face, (mouse->modifiers() & Qt::ShiftModifier) != 0);
          }
        }
      }
      return false;
    }
    default:
      return false;
  }
}
