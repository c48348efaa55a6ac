// Mesh node: events, the polydata that follows the mesh, the display node reference.
#include "MeshSegTestUtilities.h"
#include "vtkMRMLMeshDisplayNode.h"
#include "vtkMRMLMeshNode.h"
#include "vtkMeshSegScene.h"

#include <gtest/gtest.h>
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

using meshseg::SurfaceMesh;
using meshseg::testing::MakeTestCube;

namespace {

struct EventCounter
{
  explicit EventCounter(vtkObject* object, unsigned long event)
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback([](vtkObject*, unsigned long, void* self, void*) { ++static_cast<EventCounter*>(self)->Count; });
    object->AddObserver(event, this->Callback);
  }
  int Count = 0;
  vtkNew<vtkCallbackCommand> Callback;
};

} // namespace

TEST(vtkMRMLMeshNode, PolyDataHasTheMeshTopologyAndPoints)
{
  vtkNew<vtkMRMLMeshNode> node;
  node->SetMesh(MakeTestCube());
  vtkPolyData* polyData = node->GetPolyData();
  EXPECT_EQ(polyData->GetNumberOfPoints(), 8);
  EXPECT_EQ(polyData->GetNumberOfPolys(), 12);
  ASSERT_NE(polyData->GetPointData()->GetNormals(), nullptr);
  double p[3];
  polyData->GetPoint(7, p);
  const auto& q = node->GetMesh().point(SurfaceMesh::VertexHandle(7));
  EXPECT_EQ(p[0], q[0]);
  EXPECT_EQ(p[2], q[2]);
}

TEST(vtkMRMLMeshNode, MovingPointsUpdatesThePolyDataInPlace)
{
  vtkNew<vtkMRMLMeshNode> node;
  node->SetMesh(MakeTestCube());
  vtkPolyData* polyData = node->GetPolyData();
  vtkCellArray* cells = polyData->GetPolys();
  EventCounter meshEvents(node, vtkMRMLMeshNode::MeshModifiedEvent);

  auto& mesh = node->GetMutableMesh();
  mesh.set_point(SurfaceMesh::VertexHandle(0), SurfaceMesh::Point(-5.0, -6.0, -7.0));
  node->PointsModified();
  EXPECT_EQ(meshEvents.Count, 1);
  EXPECT_EQ(node->GetPolyData(), polyData) << "same polydata object";
  EXPECT_EQ(node->GetPolyData()->GetPolys(), cells) << "cells are not rebuilt when only points move";
  double p[3];
  polyData->GetPoint(0, p);
  EXPECT_EQ(p[0], -5.0);
  EXPECT_EQ(p[2], -7.0);

  node->SetMesh(MakeTestCube(3.0)); // a topology change rebuilds
  EXPECT_EQ(meshEvents.Count, 2);
  EXPECT_NE(node->GetPolyData()->GetPolys(), cells);
}

TEST(vtkMRMLMeshNode, ASharedMeshNeverChangesAfterwards)
{
  // ShareMesh hands the mesh out without a copy; the node copies it before its next change.
  vtkNew<vtkMRMLMeshNode> node;
  node->SetMesh(MakeTestCube());
  const std::shared_ptr<const SurfaceMesh> shared = node->ShareMesh();
  EXPECT_EQ(shared.get(), &node->GetMesh()) << "shared, not copied";
  node->GetMutableMesh().set_point(SurfaceMesh::VertexHandle(0), SurfaceMesh::Point(-5.0, -6.0, -7.0));
  node->PointsModified();
  EXPECT_NE(shared.get(), &node->GetMesh());
  EXPECT_EQ(node->GetMesh().point(SurfaceMesh::VertexHandle(0)), SurfaceMesh::Point(-5.0, -6.0, -7.0));
  EXPECT_EQ(shared->point(SurfaceMesh::VertexHandle(0)), MakeTestCube().point(SurfaceMesh::VertexHandle(0)));
  EXPECT_EQ(node->GetPolyData()->GetPoint(0)[0], -5.0);

  // Once no one else holds it, the node changes its own mesh in place.
  const SurfaceMesh* own = &node->GetMesh();
  node->GetMutableMesh().set_point(SurfaceMesh::VertexHandle(1), SurfaceMesh::Point(1.0, 2.0, 3.0));
  EXPECT_EQ(&node->GetMesh(), own);

  // The moving vertices' normals and SetPoints copy a shared mesh too.
  const std::shared_ptr<const SurfaceMesh> second = node->ShareMesh();
  std::vector<SurfaceMesh::Point> points(second->points(), second->points() + second->n_vertices());
  points[2] = SurfaceMesh::Point(9.0, 9.0, 9.0);
  node->SetPoints(points);
  EXPECT_EQ(second->point(SurfaceMesh::VertexHandle(2)), MakeTestCube().point(SurfaceMesh::VertexHandle(2)));
  EXPECT_EQ(node->GetMesh().point(SurfaceMesh::VertexHandle(2)), SurfaceMesh::Point(9.0, 9.0, 9.0));

  node->Lock("a drag in progress");
  EXPECT_THROW(node->ShareMesh(), std::logic_error) << "a live drag edits the mesh in place";
  node->Unlock();
}

TEST(vtkMRMLMeshNode, AnAdoptedMeshIsCopiedBeforeTheFirstChange)
{
  vtkNew<vtkMRMLMeshNode> node;
  node->SetMesh(MakeTestCube());
  EventCounter meshEvents(node, vtkMRMLMeshNode::MeshModifiedEvent);
  const unsigned long topology = node->GetTopologyVersion();
  auto bigger = std::make_shared<SurfaceMesh>(MakeTestCube(3.0));
  bigger->update_normals();
  const std::shared_ptr<const SurfaceMesh> adopted = bigger;
  node->AdoptMesh(adopted);
  EXPECT_EQ(&node->GetMesh(), adopted.get());
  EXPECT_EQ(meshEvents.Count, 1);
  EXPECT_GT(node->GetTopologyVersion(), topology);
  EXPECT_EQ(node->GetPolyData()->GetPoint(7)[0], adopted->point(SurfaceMesh::VertexHandle(7))[0]);

  const SurfaceMesh::Point before = adopted->point(SurfaceMesh::VertexHandle(3));
  node->GetMutableMesh().set_point(SurfaceMesh::VertexHandle(3), SurfaceMesh::Point(0.5, 0.5, 0.5));
  node->PointsModified(std::vector<int>{ 3 });
  EXPECT_EQ(adopted->point(SurfaceMesh::VertexHandle(3)), before) << "the adopted mesh stays as it was";
  EXPECT_EQ(node->GetMesh().point(SurfaceMesh::VertexHandle(3)), SurfaceMesh::Point(0.5, 0.5, 0.5));
  const SurfaceMesh* current = &node->GetMesh();
  EXPECT_THROW(node->AdoptMesh(nullptr), std::invalid_argument);
  EXPECT_EQ(&node->GetMesh(), current);
}

TEST(vtkMRMLMeshNode, ModifyBlockerFiresEachEventOnce)
{
  vtkNew<vtkMRMLMeshNode> node;
  node->SetMesh(MakeTestCube());
  EventCounter meshEvents(node, vtkMRMLMeshNode::MeshModifiedEvent);
  EventCounter modified(node, vtkCommand::ModifiedEvent);
  {
    vtkMRMLMeshSegNodeModifyBlocker blocker(node);
    for (int i = 0; i < 10; ++i)
    {
      node->GetMutableMesh().set_point(SurfaceMesh::VertexHandle(1), SurfaceMesh::Point(i, i, i));
      node->PointsModified();
      node->SetName("name " + std::to_string(i));
    }
    EXPECT_EQ(meshEvents.Count, 0);
    EXPECT_EQ(modified.Count, 0);
  }
  EXPECT_EQ(meshEvents.Count, 1);
  EXPECT_EQ(modified.Count, 1);
}

TEST(vtkMRMLMeshNode, DisplayNodeIsFoundThroughTheScene)
{
  vtkNew<vtkMeshSegScene> scene;
  vtkNew<vtkMRMLMeshDisplayNode> display;
  vtkNew<vtkMRMLMeshNode> node;
  scene->AddNode(display);
  node->SetDisplayNodeID(display->GetID());
  EXPECT_EQ(node->GetDisplayNode(), nullptr) << "not in a scene yet";
  scene->AddNode(node);
  EXPECT_EQ(node->GetDisplayNode(), display.GetPointer());
  EXPECT_THROW(display->SetOpacity(1.5), std::invalid_argument);
  EXPECT_THROW(display->SetColor({ 0.5, -0.1, 0.2 }), std::invalid_argument);
  EXPECT_THROW(display->SetSliceIntersectionThickness(0.0), std::invalid_argument);
  EXPECT_EQ(display->GetOpacity(), 1.0);
}
