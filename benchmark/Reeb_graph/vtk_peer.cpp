// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "vtk_peer.h"

#include <vtkCellArray.h>
#include <vtkDataSetAttributes.h>
#include <vtkPointData.h>
#include <vtkDoubleArray.h>
#include <vtkEdgeListIterator.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkReebGraph.h>
#include <vtkSmartPointer.h>

struct Vtk_peer::Impl
{
  vtkSmartPointer<vtkPolyData> mesh;
  vtkSmartPointer<vtkDoubleArray> field;
  vtkSmartPointer<vtkReebGraph> graph;
};

Vtk_peer::Vtk_peer(const std::vector<double>& xyz, const std::vector<long long>& triangles,
                   const std::vector<double>& values)
  : impl_(new Impl)
{
  const vtkIdType n = vtkIdType(xyz.size() / 3);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  for(vtkIdType i = 0; i < n; ++i) points->SetPoint(i, xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
  vtkNew<vtkCellArray> cells;
  cells->AllocateExact(vtkIdType(triangles.size() / 3), vtkIdType(triangles.size()));
  for(std::size_t t = 0; t + 2 < triangles.size(); t += 3) {
    const vtkIdType ids[3] = {vtkIdType(triangles[t]), vtkIdType(triangles[t + 1]), vtkIdType(triangles[t + 2])};
    cells->InsertNextCell(3, ids);
  }
  impl_->mesh = vtkSmartPointer<vtkPolyData>::New();
  impl_->mesh->SetPoints(points);
  impl_->mesh->SetPolys(cells);
  impl_->field = vtkSmartPointer<vtkDoubleArray>::New();
  impl_->field->SetName("f");
  impl_->field->SetNumberOfComponents(1);
  impl_->field->SetNumberOfTuples(n);
  for(vtkIdType i = 0; i < n; ++i) impl_->field->SetValue(i, values[std::size_t(i)]);
  impl_->mesh->GetPointData()->SetScalars(impl_->field);
}

Vtk_peer::~Vtk_peer() { delete impl_; }

int Vtk_peer::build()
{
  impl_->graph = vtkSmartPointer<vtkReebGraph>::New();
  return impl_->graph->Build(impl_->mesh, impl_->field);
}

std::string Vtk_peer::error_text(int code)
{
  switch(code) {
    case vtkReebGraph::ERR_INCORRECT_FIELD: return "ERR_INCORRECT_FIELD";
    case vtkReebGraph::ERR_NO_SUCH_FIELD: return "ERR_NO_SUCH_FIELD";
    case vtkReebGraph::ERR_NOT_A_SIMPLICIAL_MESH: return "ERR_NOT_A_SIMPLICIAL_MESH";
    default: return "code " + std::to_string(code);
  }
}

std::size_t Vtk_peer::number_of_nodes() const { return std::size_t(impl_->graph->GetNumberOfVertices()); }
std::size_t Vtk_peer::number_of_arcs() const { return std::size_t(impl_->graph->GetNumberOfEdges()); }

void Vtk_peer::signature(std::vector<long long>& node_vertices,
                         std::vector<std::pair<long long, long long> >& arcs) const
{
  vtkReebGraph* g = impl_->graph;
  vtkDataArray* ids = vtkArrayDownCast<vtkDataArray>(g->GetVertexData()->GetAbstractArray("Vertex Ids"));
  auto vertex_of = [&](vtkIdType node) -> long long {
    return ids ? (long long)ids->GetTuple1(node) : (long long)node;
  };
  node_vertices.clear();
  for(vtkIdType v = 0; v < g->GetNumberOfVertices(); ++v) node_vertices.push_back(vertex_of(v));
  arcs.clear();
  vtkNew<vtkEdgeListIterator> it;
  g->GetEdges(it);
  while(it->HasNext()) {
    const vtkEdgeType e = it->Next();
    arcs.emplace_back(vertex_of(e.Source), vertex_of(e.Target));
  }
}
