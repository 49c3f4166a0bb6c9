#include "core/loop_subdivision.hpp"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/LoopT.hh>

#include "core/errors.hpp"
#include "core/manifold_check.hpp"
#include "core/topology.hpp"

namespace fa {
namespace {

// Double positions, so that subdividing does not round the input through float.
struct DoubleTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
using SubdivisionMesh = OpenMesh::TriMesh_ArrayKernelT<DoubleTraits>;

}  // namespace

Mesh loop_subdivide(const Mesh& mesh, int levels) {
  if (levels < 0) throw InputError("subdivision levels must be >= 0, got " + std::to_string(levels));
  // OpenMesh would print a message and drop a face that is not manifold: check first.
  const ManifoldDefects defects = find_manifold_defects(mesh, build_topology(mesh));
  if (!defects.oriented_manifold())
    throw InputError("Loop subdivision needs an oriented manifold; vertex " + std::to_string(defects.first_bad_vertex) +
                     " is at a defect");
  SubdivisionMesh om;
  om.reserve(mesh.positions.size(), mesh.faces.size() * 3 / 2 + 3, mesh.faces.size());
  std::vector<SubdivisionMesh::VertexHandle> handles;
  handles.reserve(mesh.positions.size());
  for (const Vec3& p : mesh.positions) handles.push_back(om.add_vertex({p.x(), p.y(), p.z()}));
  for (const Face& face : mesh.faces) om.add_face(handles[face[0]], handles[face[1]], handles[face[2]]);

  OpenMesh::Subdivider::Uniform::LoopT<SubdivisionMesh, double> loop;
  loop.attach(om);
  loop(static_cast<size_t>(levels));
  loop.detach();

  Mesh out;
  out.positions.reserve(om.n_vertices());
  for (const auto v : om.vertices()) {
    const OpenMesh::Vec3d& p = om.point(v);
    out.positions.emplace_back(p[0], p[1], p[2]);
  }
  out.faces.reserve(om.n_faces());
  for (const auto f : om.faces()) {
    Face face{};
    int corner = 0;
    for (const auto v : om.fv_range(f)) face[corner++] = v.idx();
    out.faces.push_back(face);
  }
  return out;
}

}  // namespace fa
