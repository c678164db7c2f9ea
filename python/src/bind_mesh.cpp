// aniso.Mesh: the library's Mesh, its arrays seen from numpy without copies.
#include <pybind11/stl.h>

#include "bind.hpp"

#include "convert.hpp"
#include "core/error.hpp"
#include "mesh/check.hpp"

namespace aniso::py {

namespace {

/// Builds a Mesh from arrays, every one checked (shapes, finite points, indices in range).
Mesh make_mesh(pyb::handle points, pyb::handle cells, pyb::handle cell_refs, pyb::handle facets, pyb::handle facet_refs,
               pyb::handle vertex_refs, pyb::handle corners, pyb::handle required) {
  Mesh m;
  m.xyz = finite_rows(points, "points", -1, {2, 3}, &m.dim);
  const Index n = static_cast<Index>(m.xyz.size() / m.dim);
  const pyb::array c = pyb::array::ensure(cells);
  if (!c || c.ndim() != 2 || (c.shape(1) != 3 && c.shape(1) != 4))
    throw InputError("cells", 0, "expected shape (m, 3) (triangles) or (m, 4) (tetrahedra)");
  const int k = static_cast<int>(c.shape(1));
  if (k == 4 && m.dim != 3) throw InputError("cells", 0, "tetrahedra need points in 3D (points of shape (n, 3))");
  std::vector<Index> cv = index_rows(cells, "cells", -1, k, n);
  const long n_cells = static_cast<long>(cv.size() / k);
  if (n_cells == 0) throw InputError("cells", 0, "no cells");
  std::vector<int> cr = refs(cell_refs, "refs", n_cells);
  // the boundary entities: edges of a planar or surface mesh, triangles of a volume mesh
  const int fk = k == 4 ? 3 : 2;
  std::vector<Index> fv;
  if (!facets.is_none()) fv = index_rows(facets, "facets", -1, fk, n);
  std::vector<int> fr = refs(facet_refs, "facet_refs", static_cast<long>(fv.size() / fk));
  if (facets.is_none() && !facet_refs.is_none()) throw InputError("facet_refs", 0, "given without facets");
  m.vertex_ref = refs(vertex_refs, "vertex_refs", n);
  m.vertex_tags.assign(static_cast<size_t>(n), 0);
  auto tag = [&](pyb::handle list, const char* name, std::uint8_t bit) {
    if (list.is_none()) return;
    for (Index v : index_rows(list, name, -1, 0, n)) m.vertex_tags[v] |= bit;
  };
  tag(corners, "corners", kTagCorner);
  tag(required, "required", kTagRequired);
  if (k == 4) {
    m.tetrahedra = std::move(cv);
    m.tetrahedron_ref = std::move(cr);
    m.tetrahedron_tags.assign(static_cast<size_t>(n_cells), 0);
    m.triangles = std::move(fv);
    m.triangle_ref = std::move(fr);
    m.triangle_tags.assign(m.triangle_ref.size(), 0);
  } else {
    m.triangles = std::move(cv);
    m.triangle_ref = std::move(cr);
    m.triangle_tags.assign(static_cast<size_t>(n_cells), 0);
    m.edges = std::move(fv);
    m.edge_ref = std::move(fr);
    m.edge_tags.assign(m.edge_ref.size(), 0);
  }
  return m;
}

std::vector<Index> tagged(const Mesh& m, std::uint8_t bit) {
  std::vector<Index> out;
  for (Index v = 0; v < m.n_vertices(); ++v)
    if (m.vertex_tags[v] & bit) out.push_back(v);
  return out;
}

const char* kind(const Mesh& m) {
  if (m.n_tetrahedra() > 0) return "volume";
  if (m.n_triangles() > 0) return m.dim == 2 ? "planar" : "surface";
  return "empty";
}

}  // namespace

void bind_mesh(pyb::module_& m) {
  pyb::class_<Mesh>(m, "Mesh", R"(A simplicial mesh: planar triangles, tetrahedra or a triangulated surface.

Mesh(points, cells, refs=None, facets=None, facet_refs=None, vertex_refs=None, corners=None,
     required=None)

points: (n, 2) or (n, 3) floats; cells: (m, 3) triangles or (m, 4) tetrahedra (0-based);
refs: (m,) cell refs; facets: the boundary entities with their refs, (k, 2) edges of a planar or
surface mesh or (k, 3) triangles of a volume mesh (missing boundary facets are added by adapt
with ref 0); corners, required: vertex indices never moved or removed.
The array attributes are views of the mesh's own storage (no copy); the mesh stays alive as long
as one of them does.)")
      .def(pyb::init(&make_mesh), pyb::arg("points"), pyb::arg("cells"), pyb::arg("refs") = pyb::none(),
           pyb::arg("facets") = pyb::none(), pyb::arg("facet_refs") = pyb::none(), pyb::arg("vertex_refs") = pyb::none(),
           pyb::arg("corners") = pyb::none(), pyb::arg("required") = pyb::none())
      .def_property_readonly("dim", [](const Mesh& s) { return s.dim; }, "ambient dimension (2 or 3)")
      .def_property_readonly("cell_dim", [](const Mesh& s) { return s.cell_dim(); }, "dimension of the cells")
      .def_property_readonly("kind", &kind, "'planar', 'surface', 'volume' or 'empty'")
      .def_property_readonly("n_vertices", [](const Mesh& s) { return s.n_vertices(); })
      .def_property_readonly("n_cells", [](const Mesh& s) { return s.n_cells(); })
      .def_property_readonly("points", [](pyb::object self) { return view(self.cast<Mesh&>().xyz, self.cast<Mesh&>().dim, self); })
      .def_property_readonly("cells", [](pyb::object self) {
        Mesh& s = self.cast<Mesh&>();
        return s.n_tetrahedra() > 0 ? view(s.tetrahedra, 4, self) : view(s.triangles, 3, self);
      })
      .def_property_readonly("refs", [](pyb::object self) {
        Mesh& s = self.cast<Mesh&>();
        return s.n_tetrahedra() > 0 ? view(s.tetrahedron_ref, 0, self) : view(s.triangle_ref, 0, self);
      }, "the cells' refs")
      .def_property_readonly("facets", [](pyb::object self) {
        Mesh& s = self.cast<Mesh&>();
        return s.n_tetrahedra() > 0 ? view(s.triangles, 3, self) : view(s.edges, 2, self);
      }, "the boundary entities: edges (planar, surface) or triangles (volume)")
      .def_property_readonly("facet_refs", [](pyb::object self) {
        Mesh& s = self.cast<Mesh&>();
        return s.n_tetrahedra() > 0 ? view(s.triangle_ref, 0, self) : view(s.edge_ref, 0, self);
      })
      .def_property_readonly("vertex_refs", [](pyb::object self) { return view(self.cast<Mesh&>().vertex_ref, 0, self); })
      .def_property_readonly("edges", [](pyb::object self) { return view(self.cast<Mesh&>().edges, 2, self); })
      .def_property_readonly("edge_refs", [](pyb::object self) { return view(self.cast<Mesh&>().edge_ref, 0, self); })
      .def_property_readonly("triangles", [](pyb::object self) { return view(self.cast<Mesh&>().triangles, 3, self); })
      .def_property_readonly("triangle_refs", [](pyb::object self) { return view(self.cast<Mesh&>().triangle_ref, 0, self); })
      .def_property_readonly("tetrahedra", [](pyb::object self) { return view(self.cast<Mesh&>().tetrahedra, 4, self); })
      .def_property_readonly("tetrahedron_refs", [](pyb::object self) { return view(self.cast<Mesh&>().tetrahedron_ref, 0, self); })
      .def_property_readonly("corners", [](const Mesh& s) { return give1(tagged(s, kTagCorner)); },
                             "indices of the corner vertices (a copy)")
      .def_property_readonly("required", [](const Mesh& s) { return give1(tagged(s, kTagRequired)); },
                             "indices of the required vertices (a copy)")
      .def("check", [](const Mesh& s) { return check_mesh(s).problems; },
           "the problems check_mesh finds (orientation, indices, boundary facets listed): [] when valid")
      .def("copy", [](const Mesh& s) { return Mesh(s); })
      .def("__repr__", [](const Mesh& s) {
        return "<aniso.Mesh " + std::string(kind(s)) + ": " + std::to_string(s.n_vertices()) + " vertices, " +
               std::to_string(s.n_cells()) + " cells, " +
               std::to_string(s.n_tetrahedra() > 0 ? s.n_triangles() : s.n_edges()) + " facets>";
      });
}

}  // namespace aniso::py
