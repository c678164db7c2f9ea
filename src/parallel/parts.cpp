#include "parallel/parts.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <functional>
#include <type_traits>
#include <unordered_map>

#include "adapt/simplex.hpp"
#include "core/error.hpp"
#include "core/vec.hpp"
#include "mesh/adjacency.hpp"
#include "mesh/measure.hpp"
#include "metric/spd.hpp"

namespace aniso {

namespace {

/// The cells of a planar (D = 2) or tetrahedral (D = 3) mesh, and their facets kept with refs.
template <int D>
const std::vector<Index>& cells_of(const Mesh& m) {
  if constexpr (D == 2) return m.triangles;
  else return m.tetrahedra;
}

/// A sorted tuple of vertex indices (a facet, or an edge) as a hash key.
template <int K>
struct Key {
  std::array<Index, K> v;
  bool operator==(const Key& o) const { return v == o.v; }
};
template <int K>
struct KeyHash {
  size_t operator()(const Key<K>& k) const {
    size_t h = 1469598103934665603ull;
    for (Index x : k.v) h = (h ^ static_cast<size_t>(static_cast<std::uint32_t>(x))) * 1099511628211ull;
    return h;
  }
};
template <int K>
Key<K> sorted_key(const Index* v) {
  Key<K> k;
  std::copy(v, v + K, k.v.begin());
  std::sort(k.v.begin(), k.v.end());
  return k;
}

/// Exact coordinates as a hash key: the frozen vertices of the cuts keep theirs bit for bit.
struct Point3 {
  double x[3];
  bool operator==(const Point3& o) const { return std::memcmp(x, o.x, sizeof x) == 0; }
};
struct PointHash {
  size_t operator()(const Point3& p) const {
    size_t h = 1469598103934665603ull;
    for (double d : p.x) {
      std::uint64_t bits;
      std::memcpy(&bits, &d, sizeof bits);
      h = (h ^ bits) * 1099511628211ull;
    }
    return h;
  }
};
Point3 point_key(const Mesh& m, Index v) {
  Point3 p{{0, 0, 0}};
  for (int k = 0; k < m.dim; ++k) p.x[k] = m.point(v)[k];
  return p;
}

/// A mesh with the facets and ridge edges of its cells, indexed.
template <int D>
struct Indexed {
  const Mesh& mesh;
  CellAdjacency adjacency;
  std::unordered_map<Key<D>, Index, KeyHash<D>> facet;  ///< facets of the mesh's facet array
  std::unordered_map<Key<2>, Index, KeyHash<2>> ridge;  ///< 3D: its edges array
  explicit Indexed(const Mesh& m)
      : mesh(m),
        adjacency(build_adjacency(cells_of<D>(m), D + 1, m.n_vertices())) {
    const std::vector<Index>& f = D == 2 ? m.edges : m.triangles;
    for (size_t i = 0; i < f.size() / D; ++i) facet.emplace(sorted_key<D>(&f[D * i]), static_cast<Index>(i));
    if constexpr (D == 3)
      for (Index e = 0; e < m.n_edges(); ++e) ridge.emplace(sorted_key<2>(&m.edges[2 * e]), e);
  }
};

/// The cells of `from` added to `out`, their vertices renumbered by `to`, refs and tags kept.
template <int D>
void append_cells(const Mesh& from, const std::vector<Index>& to, Mesh& out) {
  const std::vector<Index>& cells = cells_of<D>(from);
  for (size_t c = 0; c < cells.size() / (D + 1); ++c) {
    const Index* v = &cells[(D + 1) * c];
    if constexpr (D == 2) out.add_triangle(to[v[0]], to[v[1]], to[v[2]], from.triangle_ref[c], from.triangle_tags[c]);
    else out.add_tetrahedron(to[v[0]], to[v[1]], to[v[2]], to[v[3]], from.tetrahedron_ref[c], from.tetrahedron_tags[c]);
  }
}

/// The ridge edges of `m` whose ends are both in `out` (`local`: their indices there, or kNone).
void copy_ridges(const Mesh& m, const std::vector<Index>& local, Mesh& out) {
  for (Index e = 0; e < m.n_edges(); ++e) {
    const Index a = m.edges[2 * e], b = m.edges[2 * e + 1];
    if (local[a] != kNone && local[b] != kNone) out.add_edge(local[a], local[b], m.edge_ref[e], m.edge_tags[e]);
  }
}

/// A mesh made of some vertices of `from` (each taken once, with its metric) and cells on them.
struct PartBuilder {
  PartBuilder(const Mesh& m, const std::vector<double>& m_metric)
      : from(m), metric(m_metric), local(static_cast<size_t>(m.n_vertices()), kNone) {
    out.mesh.dim = m.dim;
    out.mesh.ref_names = m.ref_names;
  }
  /// The index in `out` of vertex v of `from`, added at the first call.
  Index vertex(Index v) {
    if (local[v] == kNone) {
      const size_t n = static_cast<size_t>(sym_size(from.dim));
      local[v] = out.mesh.add_vertex(from.point(v), from.vertex_ref[v], from.vertex_tags[v]);
      out.metric.insert(out.metric.end(), &metric[n * static_cast<size_t>(v)], &metric[n * static_cast<size_t>(v)] + n);
    }
    return local[v];
  }
  const Mesh& from;
  const std::vector<double>& metric;
  MeshPart out;
  std::vector<Index> local;  ///< vertex of `from` -> vertex of `out`, or kNone
};

/// One part as a mesh of its own: its cells, their vertices, the mesh's facets and ridges among
/// them, and the cut facets (to a cell of another part) required, their vertices fixed.
template <int D>
MeshPart extract(const Indexed<D>& in, const std::vector<double>& metric, const std::vector<int>& part, int p,
             std::vector<char>& on_cut) {
  const Mesh& m = in.mesh;
  const std::vector<Index>& cells = cells_of<D>(m);
  PartBuilder build(m, metric);
  MeshPart& out = build.out;
  std::vector<Index>& local = build.local;
  auto vertex = [&](Index v) { return build.vertex(v); };
  std::vector<char> facet_taken(in.facet.size(), 0);
  const std::vector<Index>& facets = D == 2 ? m.edges : m.triangles;
  const std::vector<int>& facet_ref = D == 2 ? m.edge_ref : m.triangle_ref;
  const std::vector<std::uint8_t>& facet_tags = D == 2 ? m.edge_tags : m.triangle_tags;
  auto add_facet = [&](const Index* v, int ref, std::uint8_t tags) {
    if constexpr (D == 2) out.mesh.add_edge(vertex(v[0]), vertex(v[1]), ref, tags);
    else out.mesh.add_triangle(vertex(v[0]), vertex(v[1]), vertex(v[2]), ref, tags);
  };
  for (size_t c = 0; c < cells.size() / (D + 1); ++c) {
    if (part[c] != p) continue;
    const Index* cv = &cells[(D + 1) * c];
    Index lv[D + 1];
    for (int i = 0; i <= D; ++i) lv[i] = vertex(cv[i]);
    if constexpr (D == 2) out.mesh.add_triangle(lv[0], lv[1], lv[2], m.triangle_ref[c], m.triangle_tags[c]);
    else out.mesh.add_tetrahedron(lv[0], lv[1], lv[2], lv[3], m.tetrahedron_ref[c], m.tetrahedron_tags[c]);
    for (int i = 0; i <= D; ++i) {
      Index fv[D];
      sorted_facet(cv, D + 1, i, fv);
      const Index nb = in.adjacency.neighbor[(D + 1) * c + i];
      const bool cut = nb != kNone && part[nb / (D + 1)] != p;
      const auto it = in.facet.find(sorted_key<D>(fv));
      if (cut) {
        // frozen: the mesh's own facet there keeps its ref; a new one gets none, and the
        // orientation of the cell's side (outward normal, as boundary facets have it: the
        // surface classification reads normals from it)
        const int ref = it != in.facet.end() ? facet_ref[it->second] : 0;
        if (it != in.facet.end()) facet_taken[it->second] = 1;
        Index outward[D];
        for (int k = 0; k < D; ++k) outward[k] = cv[Simplex<D>::kFacet[i][k]];
        add_facet(outward, ref, kTagRequiredEntity);
        for (Index v : fv) {
          on_cut[v] = 1;
          out.mesh.vertex_tags[local[v]] |= kTagRequired;
        }
      } else if (it != in.facet.end() && !facet_taken[it->second]) {
        facet_taken[it->second] = 1;
        add_facet(&facets[D * static_cast<size_t>(it->second)], facet_ref[it->second], facet_tags[it->second]);
      }
    }
  }
  if constexpr (D == 3) copy_ridges(m, local, out.mesh);
  return std::move(build.out);
}

/// The parts (adapted or not) as one mesh: the cut vertices matched by their coordinates and
/// given back their tags in `in`; the cut facets and the ridges the parts found along the cuts
/// dropped, the mesh's own facets and ridges there kept once, as they were.
template <int D>
MeshPart merge(const Indexed<D>& in, const std::vector<double>& in_metric, const std::vector<char>& on_cut,
           const std::vector<MeshPart>& parts, std::vector<char>* was_cut) {
  constexpr int kN = D * (D + 1) / 2;
  const Mesh& m = in.mesh;
  std::unordered_map<Point3, Index, PointHash> cut_vertex;  // coordinates -> vertex of `in`
  for (Index v = 0; v < m.n_vertices(); ++v)
    if (on_cut[v]) cut_vertex.emplace(point_key(m, v), v);
  MeshPart out;
  out.mesh.dim = D;
  out.mesh.ref_names = m.ref_names;
  std::vector<Index> merged_of_cut(m.n_vertices(), kNone);
  std::vector<char> facet_done(in.facet.size(), 0), ridge_done(in.ridge.size(), 0);
  const std::vector<Index>& facets = D == 2 ? m.edges : m.triangles;
  const std::vector<int>& facet_ref = D == 2 ? m.edge_ref : m.triangle_ref;
  const std::vector<std::uint8_t>& facet_tags = D == 2 ? m.edge_tags : m.triangle_tags;
  for (const MeshPart& part : parts) {
    const Mesh& pm = part.mesh;
    std::vector<Index> to(pm.n_vertices());
    std::vector<Index> original(pm.n_vertices(), kNone);  // the cut vertex of `in`, or kNone
    for (Index v = 0; v < pm.n_vertices(); ++v) {
      const auto it = cut_vertex.find(point_key(pm, v));
      if (it != cut_vertex.end()) {
        original[v] = it->second;
        Index& w = merged_of_cut[it->second];
        if (w == kNone) {
          w = out.mesh.add_vertex(m.point(it->second), m.vertex_ref[it->second], m.vertex_tags[it->second]);
          if (was_cut) was_cut->resize(static_cast<size_t>(w) + 1, 0), (*was_cut)[w] = 1;
          out.metric.insert(out.metric.end(), &in_metric[kN * static_cast<size_t>(it->second)],
                            &in_metric[kN * static_cast<size_t>(it->second)] + kN);
        }
        to[v] = w;
      } else {
        to[v] = out.mesh.add_vertex(pm.point(v), pm.vertex_ref[v], pm.vertex_tags[v]);
        out.metric.insert(out.metric.end(), &part.metric[kN * static_cast<size_t>(v)],
                          &part.metric[kN * static_cast<size_t>(v)] + kN);
      }
    }
    append_cells<D>(pm, to, out.mesh);
    const std::vector<Index>& pf = D == 2 ? pm.edges : pm.triangles;
    const std::vector<int>& pf_ref = D == 2 ? pm.edge_ref : pm.triangle_ref;
    const std::vector<std::uint8_t>& pf_tags = D == 2 ? pm.edge_tags : pm.triangle_tags;
    for (size_t f = 0; f < pf.size() / D; ++f) {
      const Index* v = &pf[D * f];
      Index orig[D];
      bool all_cut = true;
      for (int k = 0; k < D; ++k) all_cut = all_cut && (orig[k] = original[v[k]]) != kNone;
      Index w[D];
      if (all_cut) {
        // the mesh's own facet there: once, as it was
        const auto it = in.facet.find(sorted_key<D>(orig));
        if (it != in.facet.end()) {
          if (facet_done[it->second]) continue;
          facet_done[it->second] = 1;
          for (int k = 0; k < D; ++k) w[k] = merged_of_cut[facets[D * static_cast<size_t>(it->second) + k]];
          if constexpr (D == 2) out.mesh.add_edge(w[0], w[1], facet_ref[it->second], facet_tags[it->second]);
          else out.mesh.add_triangle(w[0], w[1], w[2], facet_ref[it->second], facet_tags[it->second]);
          continue;
        }
        // a cut facet (extract made it required; the engine makes none): interior again. Else a
        // facet the part made on the mesh's boundary between cut vertices (where a cut meets the
        // boundary), kept below.
        if (pf_tags[f] & kTagRequiredEntity) continue;
      }
      for (int k = 0; k < D; ++k) w[k] = to[v[k]];
      if constexpr (D == 2) out.mesh.add_edge(w[0], w[1], pf_ref[f], pf_tags[f]);
      else out.mesh.add_triangle(w[0], w[1], w[2], pf_ref[f], pf_tags[f]);
    }
    if constexpr (D == 3)
      for (Index e = 0; e < pm.n_edges(); ++e) {
        const Index a = pm.edges[2 * e], b = pm.edges[2 * e + 1];
        if (original[a] != kNone && original[b] != kNone) {
          const Index ends[2] = {original[a], original[b]};
          const auto it = in.ridge.find(sorted_key<2>(ends));
          if (it == in.ridge.end() || ridge_done[it->second]) continue;
          ridge_done[it->second] = 1;
          out.mesh.add_edge(merged_of_cut[m.edges[2 * it->second]], merged_of_cut[m.edges[2 * it->second + 1]],
                            m.edge_ref[it->second], m.edge_tags[it->second]);
          continue;
        }
        out.mesh.add_edge(to[a], to[b], pm.edge_ref[e], pm.edge_tags[e]);
      }
  }
  return out;
}


/// The cells of `m` marked in `in_zone` as a mesh of their own (facets found by hashing the
/// zone's own — no adjacency of the whole mesh): its border with the other cells required and
/// its vertices there fixed (`border`), the mesh's facets among them kept (their indices in
/// `zone_facets`, by key).
template <int D>
MeshPart extract_zone(const MeshPart& whole, const std::vector<char>& in_zone, std::vector<char>& border,
                  std::unordered_map<Key<D>, Index, KeyHash<D>>& zone_facets, const std::vector<char>& marks,
                  std::vector<char>& zone_marks) {
  const Mesh& m = whole.mesh;
  const std::vector<Index>& cells = cells_of<D>(m);
  const size_t n_cells = cells.size() / (D + 1);
  std::unordered_map<Key<D>, Index, KeyHash<D>> own;  // the mesh's facets
  const std::vector<Index>& facets = D == 2 ? m.edges : m.triangles;
  for (size_t f = 0; f < facets.size() / D; ++f) own.emplace(sorted_key<D>(&facets[D * f]), static_cast<Index>(f));
  // each facet of a zone cell: how many zone cells hold it, and one orientation (the first's)
  struct Seen {
    int count;
    std::array<Index, D> outward;
    bool shared;  ///< also a facet of a cell outside the zone: the border
  };
  std::unordered_map<Key<D>, Seen, KeyHash<D>> seen;
  for (size_t c = 0; c < n_cells; ++c) {
    if (!in_zone[c]) continue;
    const Index* cv = &cells[(D + 1) * c];
    for (int i = 0; i <= D; ++i) {
      std::array<Index, D> f;
      for (int k = 0; k < D; ++k) f[k] = cv[Simplex<D>::kFacet[i][k]];
      auto [it, fresh] = seen.try_emplace(sorted_key<D>(f.data()), Seen{0, f, false});
      ++it->second.count;
    }
  }
  // the facets the zone shares with the other cells: those cells' facets on zone vertices only
  std::vector<char> zone_vertex(m.n_vertices(), 0);
  for (size_t c = 0; c < n_cells; ++c)
    if (in_zone[c])
      for (int i = 0; i <= D; ++i) zone_vertex[cells[(D + 1) * c + i]] = 1;
  for (size_t c = 0; c < n_cells; ++c) {
    if (in_zone[c]) continue;
    const Index* cv = &cells[(D + 1) * c];
    for (int i = 0; i <= D; ++i) {
      Index f[D];
      bool all = true;
      for (int k = 0; k < D && all; ++k) all = zone_vertex[f[k] = cv[Simplex<D>::kFacet[i][k]]] != 0;
      if (!all) continue;
      const auto it = seen.find(sorted_key<D>(f));
      if (it != seen.end()) it->second.shared = true;
    }
  }
  PartBuilder build(m, whole.metric);
  MeshPart& out = build.out;
  std::vector<Index>& local = build.local;
  auto vertex = [&](Index v) { return build.vertex(v); };
  for (size_t c = 0; c < n_cells; ++c) {
    if (!in_zone[c]) continue;
    const Index* cv = &cells[(D + 1) * c];
    Index lv[D + 1];
    for (int i = 0; i <= D; ++i) lv[i] = vertex(cv[i]);
    if constexpr (D == 2) out.mesh.add_triangle(lv[0], lv[1], lv[2], m.triangle_ref[c], m.triangle_tags[c]);
    else out.mesh.add_tetrahedron(lv[0], lv[1], lv[2], lv[3], m.tetrahedron_ref[c], m.tetrahedron_tags[c]);
  }
  const std::vector<int>& facet_ref = D == 2 ? m.edge_ref : m.triangle_ref;
  const std::vector<std::uint8_t>& facet_tags = D == 2 ? m.edge_tags : m.triangle_tags;
  auto add_facet = [&](const Index* v, int ref, std::uint8_t tags) {
    if constexpr (D == 2) out.mesh.add_edge(local[v[0]], local[v[1]], ref, tags);
    else out.mesh.add_triangle(local[v[0]], local[v[1]], local[v[2]], ref, tags);
  };
  for (const auto& [key, s] : seen) {
    const auto it = own.find(key);
    if (it != own.end()) {  // the mesh's own facet: kept (frozen too when it is the border)
      zone_facets.emplace(key, it->second);
      const bool on_border = s.shared;
      add_facet(&facets[D * static_cast<size_t>(it->second)], facet_ref[it->second],
                on_border ? static_cast<std::uint8_t>(facet_tags[it->second] | kTagRequiredEntity) : facet_tags[it->second]);
      if (on_border)
        for (Index v : key.v) border[v] = 1, out.mesh.vertex_tags[local[v]] |= kTagRequired;
    } else if (s.shared) {  // the border with the other cells
      add_facet(s.outward.data(), 0, kTagRequiredEntity);
      for (Index v : key.v) border[v] = 1, out.mesh.vertex_tags[local[v]] |= kTagRequired;
    }
  }
  if constexpr (D == 3) copy_ridges(m, local, out.mesh);
  zone_marks.assign(static_cast<size_t>(out.mesh.n_vertices()), 0);
  for (Index v = 0; v < m.n_vertices(); ++v)
    if (local[v] != kNone) zone_marks[local[v]] = marks[v];
  return std::move(build.out);
}

/// `whole` with its zone cells replaced by `zone` (their adapted mesh): the border vertices
/// matched by coordinates (fixed, they kept them) and given back their tags; the mesh's facets in
/// `zone_facets` replaced by the zone's, its required border facets dropped; unused vertices
/// removed.
template <int D>
MeshPart replace_zone(const MeshPart& whole, const std::vector<char>& in_zone, const std::vector<char>& border,
                  const std::unordered_map<Key<D>, Index, KeyHash<D>>& zone_facets, const MeshPart& zone,
                  const std::vector<char>& zone_marks, std::vector<char>& marks) {
  constexpr int kN = D * (D + 1) / 2;
  const Mesh& m = whole.mesh;
  std::unordered_map<Point3, Index, PointHash> border_at;
  for (Index v = 0; v < m.n_vertices(); ++v)
    if (border[v]) border_at.emplace(point_key(m, v), v);
  MeshPart out;
  out.mesh.dim = D;
  out.mesh.ref_names = m.ref_names;
  // the other cells' vertices keep their order
  const std::vector<Index>& cells = cells_of<D>(m);
  const size_t n_cells = cells.size() / (D + 1);
  std::vector<Index> kept(m.n_vertices(), kNone);
  for (size_t c = 0; c < n_cells; ++c)
    if (!in_zone[c])
      for (int i = 0; i <= D; ++i) kept[cells[(D + 1) * c + i]] = 0;
  for (Index v = 0; v < m.n_vertices(); ++v)
    if (kept[v] == 0 || border[v]) {
      kept[v] = out.mesh.add_vertex(m.point(v), m.vertex_ref[v], m.vertex_tags[v]);
      out.metric.insert(out.metric.end(), &whole.metric[kN * static_cast<size_t>(v)], &whole.metric[kN * static_cast<size_t>(v)] + kN);
    }
  for (size_t c = 0; c < n_cells; ++c) {
    if (in_zone[c]) continue;
    const Index* v = &cells[(D + 1) * c];
    if constexpr (D == 2) out.mesh.add_triangle(kept[v[0]], kept[v[1]], kept[v[2]], m.triangle_ref[c], m.triangle_tags[c]);
    else out.mesh.add_tetrahedron(kept[v[0]], kept[v[1]], kept[v[2]], kept[v[3]], m.tetrahedron_ref[c], m.tetrahedron_tags[c]);
  }
  const std::vector<Index>& facets = D == 2 ? m.edges : m.triangles;
  const std::vector<int>& facet_ref = D == 2 ? m.edge_ref : m.triangle_ref;
  const std::vector<std::uint8_t>& facet_tags = D == 2 ? m.edge_tags : m.triangle_tags;
  auto add_facet = [&](const Index* w, int ref, std::uint8_t tags) {
    if constexpr (D == 2) out.mesh.add_edge(w[0], w[1], ref, tags);
    else out.mesh.add_triangle(w[0], w[1], w[2], ref, tags);
  };
  std::vector<char> own_done(facets.size() / D, 0);
  for (size_t f = 0; f < facets.size() / D; ++f) {
    if (zone_facets.count(sorted_key<D>(&facets[D * f]))) continue;  // the zone has it
    Index w[D];
    bool ok = true;
    for (int k = 0; k < D; ++k) ok = ok && (w[k] = kept[facets[D * f + k]]) != kNone;
    if (ok) add_facet(w, facet_ref[f], facet_tags[f]);
  }
  // the zone's vertices: the border ones are the mesh's, the others new
  const Mesh& z = zone.mesh;
  std::vector<Index> to(z.n_vertices());
  std::vector<Index> original(z.n_vertices(), kNone);
  for (Index v = 0; v < z.n_vertices(); ++v) {
    const auto it = border_at.find(point_key(z, v));
    if (it != border_at.end()) {
      original[v] = it->second;
      to[v] = kept[it->second];
    } else {
      to[v] = out.mesh.add_vertex(z.point(v), z.vertex_ref[v], z.vertex_tags[v]);
      out.metric.insert(out.metric.end(), &zone.metric[kN * static_cast<size_t>(v)], &zone.metric[kN * static_cast<size_t>(v)] + kN);
    }
  }
  append_cells<D>(z, to, out.mesh);
  const std::vector<Index>& zf = D == 2 ? z.edges : z.triangles;
  const std::vector<int>& zf_ref = D == 2 ? z.edge_ref : z.triangle_ref;
  const std::vector<std::uint8_t>& zf_tags = D == 2 ? z.edge_tags : z.triangle_tags;
  for (size_t f = 0; f < zf.size() / D; ++f) {
    const Index* v = &zf[D * f];
    Index orig[D], w[D];
    bool all_border = true;
    for (int k = 0; k < D; ++k) {
      all_border = all_border && (orig[k] = original[v[k]]) != kNone;
      w[k] = to[v[k]];
    }
    if (all_border) {  // on the border: the mesh's own facet once, as it was; else nothing
      const auto it = zone_facets.find(sorted_key<D>(orig));
      if (it == zone_facets.end() || own_done[it->second]) continue;
      own_done[it->second] = 1;
      for (int k = 0; k < D; ++k) w[k] = kept[facets[D * static_cast<size_t>(it->second) + k]];
      add_facet(w, facet_ref[it->second], facet_tags[it->second]);
      continue;
    }
    add_facet(w, zf_ref[f], zf_tags[f]);
  }
  if constexpr (D == 3) {
    for (Index e = 0; e < m.n_edges(); ++e) {
      const Index a = kept[m.edges[2 * e]], b = kept[m.edges[2 * e + 1]];
      if (a != kNone && b != kNone && !(border[m.edges[2 * e]] && border[m.edges[2 * e + 1]]))
        out.mesh.add_edge(a, b, m.edge_ref[e], m.edge_tags[e]);
    }
    for (Index e = 0; e < z.n_edges(); ++e) {
      const Index a = z.edges[2 * e], b = z.edges[2 * e + 1];
      if (original[a] != kNone && original[b] != kNone) continue;  // along the border: the mesh's, above
      out.mesh.add_edge(to[a], to[b], z.edge_ref[e], z.edge_tags[e]);
    }
  }
  // the border vertices' own tags (the zone had them fixed)
  for (Index v = 0; v < m.n_vertices(); ++v)
    if (border[v]) out.mesh.vertex_tags[kept[v]] = m.vertex_tags[v];
  marks.assign(static_cast<size_t>(out.mesh.n_vertices()), 0);
  if (zone_marks.size() == static_cast<size_t>(z.n_vertices()))
    for (Index v = 0; v < z.n_vertices(); ++v)
      if (zone_marks[v]) marks[to[v]] = 1;
  return out;
}

/// The expected output of each cell, |K| √det M̄ (M̄ the mean of its vertex metrics): the work
/// its part will do.
template <int D>
std::vector<double> cell_work_in(const Mesh& m, const std::vector<double>& metric) {
  constexpr int kN = D * (D + 1) / 2;
  std::vector<double> density(m.n_vertices());
  for (Index v = 0; v < m.n_vertices(); ++v) {
    const double d = det(Sym<D>::load(&metric[kN * static_cast<size_t>(v)]));
    density[v] = d > 0 ? std::sqrt(d) : 0.0;
  }
  const std::vector<Index>& cells = cells_of<D>(m);
  std::vector<double> w(cells.size() / (D + 1));
  for (size_t c = 0; c < w.size(); ++c) {
    double mean = 0;
    for (int i = 0; i <= D; ++i) mean += density[cells[(D + 1) * c + i]] / (D + 1);
    w[c] = mean * (D == 2 ? triangle_area(m, static_cast<Index>(c)) : tetrahedron_volume(m, static_cast<Index>(c)));
  }
  return w;
}

}  // namespace

std::vector<MeshPart> split_mesh(const Mesh& mesh, const std::vector<double>& metric, const std::vector<int>& part,
                                 int n_parts, std::vector<char>& on_cut) {
  on_cut.assign(static_cast<size_t>(mesh.n_vertices()), 0);
  std::vector<MeshPart> parts;
  if (mesh.n_tetrahedra() > 0) {
    const Indexed<3> in(mesh);
    for (int p = 0; p < n_parts; ++p) parts.push_back(extract<3>(in, metric, part, p, on_cut));
  } else {
    const Indexed<2> in(mesh);
    for (int p = 0; p < n_parts; ++p) parts.push_back(extract<2>(in, metric, part, p, on_cut));
  }
  return parts;
}

MeshPart merge_parts(const Mesh& mesh, const std::vector<double>& metric, const std::vector<char>& on_cut,
                     const std::vector<MeshPart>& parts, std::vector<char>* was_cut) {
  if (was_cut) was_cut->clear();
  MeshPart out = mesh.n_tetrahedra() > 0 ? merge<3>(Indexed<3>(mesh), metric, on_cut, parts, was_cut)
                                         : merge<2>(Indexed<2>(mesh), metric, on_cut, parts, was_cut);
  if (was_cut) was_cut->resize(static_cast<size_t>(out.mesh.n_vertices()), 0);
  return out;
}

std::vector<double> cell_work(const Mesh& mesh, const std::vector<double>& metric) {
  return mesh.n_tetrahedra() > 0 ? cell_work_in<3>(mesh, metric) : cell_work_in<2>(mesh, metric);
}

MeshPart readapt_zone(const MeshPart& whole, const std::vector<char>& near, int rings, const ZoneAdapter& adapt,
                      std::vector<char>* marks_out) {
  const Mesh& m = whole.mesh;
  const bool volume = m.n_tetrahedra() > 0;
  const int k = volume ? 4 : 3;
  const std::vector<Index>& cells = volume ? m.tetrahedra : m.triangles;
  const size_t n = cells.size() / k;
  std::vector<char> vertex = near, cell(n, 0);
  for (int ring = 0; ring < rings; ++ring) {
    for (size_t c = 0; c < n; ++c)
      for (int i = 0; i < k && !cell[c]; ++i) cell[c] = vertex[cells[k * c + i]] != 0;
    for (size_t c = 0; c < n; ++c)
      if (cell[c])
        for (int i = 0; i < k; ++i) vertex[cells[k * c + i]] = 1;
  }
  std::vector<char> unused;
  std::vector<char>& marks = marks_out ? *marks_out : unused;
  if (std::find(cell.begin(), cell.end(), 1) == cell.end()) {
    marks.assign(static_cast<size_t>(m.n_vertices()), 0);
    return whole;
  }
  std::vector<char> border(static_cast<size_t>(m.n_vertices()), 0), zone_marks;
  auto run = [&](auto dim) {
    constexpr int D = decltype(dim)::value;
    std::unordered_map<Key<D>, Index, KeyHash<D>> zone_facets;
    MeshPart zone = extract_zone<D>(whole, cell, border, zone_facets, near, zone_marks);
    adapt(zone, zone_marks);
    return replace_zone<D>(whole, cell, border, zone_facets, zone, zone_marks, marks);
  };
  return volume ? run(std::integral_constant<int, 3>{}) : run(std::integral_constant<int, 2>{});
}

}  // namespace aniso
