#include "fem/level_set.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <queue>
#include <utility>
#include <type_traits>

#include "core/error.hpp"
#include "mesh/adjacency.hpp"
#include "mesh/edges.hpp"
#include "mesh/measure.hpp"

namespace aniso {

namespace {

/// The dimension of a planar triangle mesh (2) or a tetrahedral mesh (3) with one value of φ per
/// vertex; InputError naming `who` otherwise.
int check_size(const Mesh& mesh, const std::vector<double>& phi, const char* who) {
  const bool planar = mesh.dim == 2 && mesh.n_triangles() > 0 && mesh.n_tetrahedra() == 0;
  const bool volume = mesh.dim == 3 && mesh.n_tetrahedra() > 0;
  if (!planar && !volume) throw InputError("", 0, std::string(who) + ": needs a planar triangle mesh or a tetrahedral mesh");
  if (phi.size() != static_cast<size_t>(mesh.n_vertices()))
    throw InputError("", 0, std::string(who) + ": " + std::to_string(phi.size()) + " values for " +
                                std::to_string(mesh.n_vertices()) + " vertices");
  return mesh.dim;
}

/// The point of edge (p, q) where the linear function with end values (a, b) of opposite
/// "signs" (a < 0 ≤ b or b < 0 ≤ a) vanishes.
std::array<double, 2> crossing(const double* p, const double* q, double a, double b) {
  const double t = a / (a - b);
  return {p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])};
}

double segment_distance2(const double* s, const double* p) {
  const double dx = s[2] - s[0], dy = s[3] - s[1];
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p[0] - s[0]) * dx + (p[1] - s[1]) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double ex = s[0] + t * dx - p[0], ey = s[1] + t * dy - p[1];
  return ex * ex + ey * ey;
}

/// A polygon vertex carrying the values of the two linear functions being clipped.
struct ClipPoint {
  double x, y, f, g;
};
using Polygon = std::vector<ClipPoint>;

/// The part of `poly` where value(point) < 0 (negative) or ≥ 0 (!negative), value = f or g.
Polygon clip(const Polygon& poly, bool on_f, bool negative) {
  Polygon out;
  const size_t n = poly.size();
  auto value = [&](const ClipPoint& p) { return on_f ? p.f : p.g; };
  auto kept = [&](const ClipPoint& p) { return negative ? value(p) < 0 : value(p) >= 0; };
  for (size_t i = 0; i < n; ++i) {
    const ClipPoint& a = poly[i];
    const ClipPoint& b = poly[(i + 1) % n];
    if (kept(a)) out.push_back(a);
    if (kept(a) != kept(b)) {
      const double t = value(a) / (value(a) - value(b));
      out.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.f + t * (b.f - a.f), a.g + t * (b.g - a.g)});
    }
  }
  return out;
}

double polygon_area(const Polygon& poly) {
  double s = 0;
  for (size_t i = 0; i < poly.size(); ++i) {
    const ClipPoint& a = poly[i];
    const ClipPoint& b = poly[(i + 1) % poly.size()];
    s += a.x * b.y - a.y * b.x;
  }
  return 0.5 * std::fabs(s);
}

/// |{f < 0, g ≥ 0}| + |{f ≥ 0, g < 0}| over the triangle (p0, p1, p2) with f and g linear.
double symmetric_difference(const std::array<ClipPoint, 3>& tri) {
  const Polygon whole(tri.begin(), tri.end());
  const Polygon inside_h = clip(whole, true, true), outside_h = clip(whole, true, false);
  return polygon_area(clip(inside_h, false, false)) + polygon_area(clip(outside_h, false, true));
}

}  // namespace

double negative_fraction(double a, double b, double c) {
  const int negatives = (a < 0) + (b < 0) + (c < 0);
  if (negatives == 0) return 0.0;
  if (negatives == 3) return 1.0;
  // rotate so that `a` is the vertex alone on its side; the corner triangle cut off at it has
  // the fraction (a/(a − b))·(a/(a − c)) of the area
  if ((b < 0) != (a < 0) && (b < 0) != (c < 0)) std::swap(a, b);
  else if ((c < 0) != (a < 0) && (c < 0) != (b < 0)) std::swap(a, c);
  const double corner = (a / (a - b)) * (a / (a - c));
  return a < 0 ? corner : 1.0 - corner;
}


namespace {

/// A point of a tetrahedron being clipped, carrying the value of a second linear function g.
struct TetPoint {
  double x[3];
  double g;
};
using TetCell = std::array<TetPoint, 4>;

TetPoint between(const TetPoint& p, const TetPoint& q, double fp, double fq) {
  const double t = fp / (fp - fq);
  TetPoint r;
  for (int k = 0; k < 3; ++k) r.x[k] = p.x[k] + t * (q.x[k] - p.x[k]);
  r.g = p.g + t * (q.g - p.g);
  return r;
}

double cell_volume(const TetCell& c) {
  double e[3][3];
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) e[i][k] = c[i + 1].x[k] - c[0].x[k];
  const double det = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) - e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
                     e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
  return std::fabs(det) / 6;
}

/// The prism (a0 a1 a2; b0 b1 b2), lateral edges ai–bi, as three tetrahedra. Exact for the
/// prisms clipping makes: their lateral faces are plane (each lies in a face of the tetrahedron
/// or in the zero plane), so any diagonal of them splits the solid exactly.
void add_prism(const TetPoint& a0, const TetPoint& a1, const TetPoint& a2, const TetPoint& b0, const TetPoint& b1,
               const TetPoint& b2, std::vector<TetCell>& out) {
  out.push_back({a0, a1, a2, b0});
  out.push_back({a1, a2, b0, b1});
  out.push_back({a2, b0, b1, b2});
}

/// Appends the tetrahedra tiling the part of `c` where the linear function with vertex values f
/// is < 0 (0 counts as outside, as in 2D): a corner tetrahedron (one vertex negative), a prism
/// (two: the edge between them swept to the zero plane), or the cell less a corner (three).
void negative_part(const TetCell& c, const double f[4], std::vector<TetCell>& out) {
  int neg[4], pos[4], n_neg = 0, n_pos = 0;
  for (int i = 0; i < 4; ++i) (f[i] < 0 ? neg[n_neg++] : pos[n_pos++]) = i;
  auto cut = [&](int i, int j) { return between(c[i], c[j], f[i], f[j]); };
  if (n_neg == 4) out.push_back(c);
  else if (n_neg == 1) {
    const int i = neg[0];
    out.push_back({c[i], cut(i, pos[0]), cut(i, pos[1]), cut(i, pos[2])});
  } else if (n_neg == 2) {
    const int i = neg[0], j = neg[1], k = pos[0], l = pos[1];
    add_prism(c[i], cut(i, k), cut(i, l), c[j], cut(j, k), cut(j, l), out);
  } else if (n_neg == 3) {
    const int p = pos[0];
    add_prism(c[neg[0]], c[neg[1]], c[neg[2]], cut(neg[0], p), cut(neg[1], p), cut(neg[2], p), out);
  }
}

TetCell tet_cell(const Mesh& mesh, Index t) {
  TetCell c;
  for (int i = 0; i < 4; ++i) {
    const double* p = mesh.point(mesh.tetrahedra[4 * static_cast<size_t>(t) + i]);
    c[i] = {{p[0], p[1], p[2]}, 0.0};
  }
  return c;
}

/// The measure of {φ + offset < 0}: enclosed_measure, and the mass correction's trial shifts.
double measure_below(const Mesh& mesh, const std::vector<double>& phi, double offset) {
  double measure = 0;
  if (mesh.dim == 3) {
    for (Index t = 0; t < mesh.n_tetrahedra(); ++t) {
      const Index* v = &mesh.tetrahedra[4 * static_cast<size_t>(t)];
      const double f = negative_fraction(phi[v[0]] + offset, phi[v[1]] + offset, phi[v[2]] + offset, phi[v[3]] + offset);
      if (f > 0) measure += f * tetrahedron_volume(mesh, t);
    }
    return measure;
  }
  for (Index t = 0; t < mesh.n_triangles(); ++t) {
    const Index* v = &mesh.triangles[3 * static_cast<size_t>(t)];
    const double f = negative_fraction(phi[v[0]] + offset, phi[v[1]] + offset, phi[v[2]] + offset);
    if (f > 0) measure += f * triangle_area(mesh, t);
  }
  return measure;
}

/// Squared distance from p to the segment s (x0 y0 x1 y1).
double piece_distance2(const double* s, const double* p, std::integral_constant<int, 2>) { return segment_distance2(s, p); }

/// Squared distance from p to the triangle s (x0 y0 z0 x1 ... z2): the closest point by the
/// Voronoi regions of the triangle's vertices, edges and face (Ericson, Real-Time Collision
/// Detection 5.1.5).
double piece_distance2(const double* s, const double* p, std::integral_constant<int, 3>) {
  const double *a = s, *b = s + 3, *c = s + 6;
  auto sub = [](const double* u, const double* v) { return std::array<double, 3>{u[0] - v[0], u[1] - v[1], u[2] - v[2]}; };
  auto dot = [](const std::array<double, 3>& u, const std::array<double, 3>& v) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; };
  const auto ab = sub(b, a), ac = sub(c, a), ap = sub(p, a);
  auto dist2_to = [&](double u, double v) {  // the point a + u ab + v ac
    double d2 = 0;
    for (int k = 0; k < 3; ++k) {
      const double e = a[k] + u * ab[k] + v * ac[k] - p[k];
      d2 += e * e;
    }
    return d2;
  };
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return dist2_to(0, 0);
  const auto bp = sub(p, b);
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return dist2_to(1, 0);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return dist2_to(d1 / (d1 - d3), 0);
  const auto cp = sub(p, c);
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return dist2_to(0, 1);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return dist2_to(0, d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return dist2_to(1 - w, w);
  }
  const double sum = va + vb + vc;
  if (!(sum > 0)) {  // a degenerate (zero-area) triangle: the nearest of its edges
    double best = 1e300;
    for (int e = 0; e < 3; ++e) {
      const double* q = s + 3 * e;
      const double* r = s + 3 * ((e + 1) % 3);
      const auto qr = sub(r, q), qp = sub(p, q);
      const double len2 = dot(qr, qr);
      const double t = len2 > 0 ? std::clamp(dot(qp, qr) / len2, 0.0, 1.0) : 0.0;
      double d = 0;
      for (int k = 0; k < 3; ++k) d += (q[k] + t * qr[k] - p[k]) * (q[k] + t * qr[k] - p[k]);
      best = std::min(best, d);
    }
    return best;
  }
  return dist2_to(vb / sum, vc / sum);
}

/// The capped distances from the vertices to pieces of dimension D − 1 (segments in the plane,
/// triangles in space; D·D coordinates each) by a bucket grid of cap-wide cells over the pieces'
/// box grown by the cap (at most 512 cells per side in 2D, 128 in 3D): a vertex within the cap
/// of a piece finds it in the cells within the cap of its own.
template <int D>
std::vector<double> capped_distances(const Mesh& mesh, const std::vector<double>& pieces, double cap) {
  constexpr int stride = D * D;
  const size_t n_pieces = pieces.size() / stride;
  const Index nv = mesh.n_vertices();
  std::vector<double> distance(nv, cap);
  if (n_pieces == 0) return distance;
  double lo[D], hi[D], cell[D];
  int cells[D];
  for (int k = 0; k < D; ++k) lo[k] = hi[k] = pieces[k];
  for (size_t s = 0; s < n_pieces; ++s)
    for (int e = 0; e < D; ++e)
      for (int k = 0; k < D; ++k) {
        lo[k] = std::min(lo[k], pieces[stride * s + D * e + k]);
        hi[k] = std::max(hi[k], pieces[stride * s + D * e + k]);
      }
  const double most = D == 2 ? 512.0 : 128.0;
  for (int k = 0; k < D; ++k) {
    lo[k] -= cap;
    hi[k] += cap;
    cells[k] = static_cast<int>(std::clamp(std::ceil((hi[k] - lo[k]) / cap), 1.0, most));
    cell[k] = (hi[k] - lo[k]) / cells[k];
  }
  auto cell_of = [&](double x, int k) {
    return std::clamp(static_cast<int>(std::floor((x - lo[k]) / cell[k])), 0, cells[k] - 1);
  };
  auto flat = [&](const int* c) {
    size_t f = 0;
    for (int k = D - 1; k >= 0; --k) f = f * cells[k] + c[k];
    return f;
  };
  size_t n_cells = 1;
  for (int k = 0; k < D; ++k) n_cells *= cells[k];
  // visits the cells of the box [first, last] (inclusive, per axis)
  auto for_box = [&](const int* first, const int* last, auto&& visit) {
    int c[D];
    for (int k = 0; k < D; ++k) c[k] = first[k];
    while (true) {
      visit(flat(c));
      int k = 0;
      while (k < D && ++c[k] > last[k]) c[k] = first[k], ++k;
      if (k == D) return;
    }
  };
  auto piece_box = [&](size_t s, int* first, int* last) {
    for (int k = 0; k < D; ++k) {
      double a = pieces[stride * s + k], b = a;
      for (int e = 1; e < D; ++e) {
        a = std::min(a, pieces[stride * s + D * e + k]);
        b = std::max(b, pieces[stride * s + D * e + k]);
      }
      first[k] = cell_of(a, k);
      last[k] = cell_of(b, k);
    }
  };
  std::vector<Index> start(n_cells + 1, 0), items;
  int first[D], last[D];
  for (size_t s = 0; s < n_pieces; ++s) {
    piece_box(s, first, last);
    for_box(first, last, [&](size_t c) { ++start[c + 1]; });
  }
  for (size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
  items.resize(start.back());
  {
    std::vector<Index> fill(start.begin(), start.end() - 1);
    for (size_t s = 0; s < n_pieces; ++s) {
      piece_box(s, first, last);
      for_box(first, last, [&](size_t c) { items[fill[c]++] = static_cast<Index>(s); });
    }
  }
  for (Index i = 0; i < nv; ++i) {
    const double* p = mesh.point(i);
    double best2 = cap * cap;
    bool in_box = true;
    for (int k = 0; k < D; ++k) in_box = in_box && p[k] >= lo[k] && p[k] <= hi[k];
    if (in_box) {
      for (int k = 0; k < D; ++k) {
        const int reach = static_cast<int>(std::ceil(cap / cell[k]));
        first[k] = std::max(0, cell_of(p[k], k) - reach);
        last[k] = std::min(cells[k] - 1, cell_of(p[k], k) + reach);
      }
      for_box(first, last, [&](size_t c) {
        for (Index m = start[c]; m < start[c + 1]; ++m)
          best2 = std::min(best2, piece_distance2(&pieces[stride * static_cast<size_t>(items[m])], p,
                                                  std::integral_constant<int, D>()));
      });
    }
    distance[i] = std::sqrt(best2);
  }
  return distance;
}

void check_cap(double cap, const char* who) {
  if (!(cap > 0) || !std::isfinite(cap)) throw InputError("", 0, std::string(who) + ": the cap must be a positive length");
}

}  // namespace

double negative_fraction(double a, double b, double c, double d) {
  const double f[4] = {a, b, c, d};
  int neg[4], pos[4], n_neg = 0, n_pos = 0;
  for (int i = 0; i < 4; ++i) (f[i] < 0 ? neg[n_neg++] : pos[n_pos++]) = i;
  // s(i, j): where the edge i → j crosses zero, as a fraction of the edge. The pieces are those
  // of negative_part, their volumes as fractions of the cell's (determinants of barycentric
  // coordinates): a corner cut at s, t, u from its vertex is s·t·u of the cell; the wedge of
  // negatives i, j (positives k, l) is the prism (i, ik, il; j, jk, jl), its three tetrahedra
  // s_ik s_il, (1 − s_ik) s_il s_jk and (1 − s_il) s_jk s_jl.
  auto s = [&](int i, int j) { return f[i] / (f[i] - f[j]); };
  auto corner = [&](int i) {
    double product = 1;
    for (int j = 0; j < 4; ++j)
      if (j != i) product *= s(i, j);
    return product;
  };
  switch (n_neg) {
    case 0: return 0.0;
    case 1: return corner(neg[0]);
    case 3: return 1.0 - corner(pos[0]);
    case 4: return 1.0;
    default: {
      const int i = neg[0], j = neg[1], k = pos[0], l = pos[1];
      const double ik = s(i, k), il = s(i, l), jk = s(j, k), jl = s(j, l);
      return ik * il + (1 - ik) * il * jk + (1 - il) * jk * jl;
    }
  }
}

double enclosed_measure(const Mesh& mesh, const std::vector<double>& phi) {
  check_size(mesh, phi, "enclosed_measure");
  return measure_below(mesh, phi, 0.0);
}

std::vector<double> zero_segments(const Mesh& mesh, const std::vector<double>& phi) {
  if (check_size(mesh, phi, "zero_segments") != 2) throw InputError("", 0, "zero_segments: needs a planar triangle mesh");
  std::vector<double> segments;
  for (Index t = 0; t < mesh.n_triangles(); ++t) {
    const Index* v = &mesh.triangles[3 * static_cast<size_t>(t)];
    const int negatives = (phi[v[0]] < 0) + (phi[v[1]] < 0) + (phi[v[2]] < 0);
    if (negatives == 0 || negatives == 3) continue;
    for (int k = 0; k < 3; ++k) {
      const Index a = v[k], b = v[(k + 1) % 3];
      if ((phi[a] < 0) == (phi[b] < 0)) continue;
      const auto p = crossing(mesh.point(a), mesh.point(b), phi[a], phi[b]);
      segments.push_back(p[0]);
      segments.push_back(p[1]);
    }
  }
  return segments;
}

namespace {
/// The zero set of φ in tetrahedron t (none, one or two triangles), appended to `out` (stride 9).
void append_zero_triangles(const Mesh& mesh, const std::vector<double>& phi, Index t, std::vector<double>& out) {
  auto push = [&](const std::array<double, 3>& p) { out.insert(out.end(), p.begin(), p.end()); };
  const Index* v = &mesh.tetrahedra[4 * static_cast<size_t>(t)];
  int neg[4], pos[4], n_neg = 0, n_pos = 0;
  for (int i = 0; i < 4; ++i) (phi[v[i]] < 0 ? neg[n_neg++] : pos[n_pos++]) = i;
  if (n_neg == 0 || n_neg == 4) return;
  auto cut = [&](int i, int j) {
    const double* p = mesh.point(v[i]);
    const double* q = mesh.point(v[j]);
    const double s = phi[v[i]] / (phi[v[i]] - phi[v[j]]);
    return std::array<double, 3>{p[0] + s * (q[0] - p[0]), p[1] + s * (q[1] - p[1]), p[2] + s * (q[2] - p[2])};
  };
  if (n_neg == 2) {  // a quadrilateral (i k, i l, j l, j k): two triangles
    const auto ik = cut(neg[0], pos[0]), il = cut(neg[0], pos[1]), jl = cut(neg[1], pos[1]), jk = cut(neg[1], pos[0]);
    push(ik), push(il), push(jl);
    push(ik), push(jl), push(jk);
  } else {  // the lone vertex's three edges
    const int lone = n_neg == 1 ? neg[0] : pos[0];
    for (int j = 0; j < 4; ++j)
      if (j != lone) push(cut(lone, j));
  }
}

/// Capped distances from the vertices of a tetrahedral mesh to the zero set of φ, by propagating
/// closest triangles through the mesh's edges (Dijkstra order): the vertices of each cut cell
/// start with their distance to the triangles of the cut cells around them; a vertex then tries,
/// for each neighbour settled before it, the neighbour's closest triangle and the triangles of
/// the cut cells face-adjacent to that triangle's cell — so the closest point walks along the
/// zero set as the front moves out, a cell per edge. Why not the bucket grid of the plane: its
/// cost grows as (band / cell)³ in space, and the band the transport needs (the distance the
/// interface moves in a window) is often tens of cells wide; this costs a few triangle distances
/// per edge whatever the band. Its answer is a distance to a triangle of the zero set, so never
/// below the true distance.
std::vector<double> propagated_distances(const Mesh& mesh, const std::vector<double>& phi, double cap,
                                         Index* n_pieces) {
  const Index nv = mesh.n_vertices();
  std::vector<Index> offsets(nv + 1, 0), neighbors;
  {
    const std::vector<Index> edges = unique_edges(mesh.tetrahedra, 4);
    for (size_t e = 0; e < edges.size(); e += 2) ++offsets[edges[e] + 1], ++offsets[edges[e + 1] + 1];
    for (Index i = 0; i < nv; ++i) offsets[i + 1] += offsets[i];
    neighbors.resize(offsets[nv]);
    std::vector<Index> fill(offsets.begin(), offsets.end() - 1);
    for (size_t e = 0; e < edges.size(); e += 2) {
      neighbors[fill[edges[e]]++] = edges[e + 1];
      neighbors[fill[edges[e + 1]]++] = edges[e];
    }
  }
  // the pieces of cell t are pieces[9 first[t] .. 9 first[t + 1])
  std::vector<double> pieces, best2(nv, cap * cap);
  std::vector<Index> first(mesh.n_tetrahedra() + 1, 0), cell_of_piece;
  for (Index t = 0; t < mesh.n_tetrahedra(); ++t) {
    append_zero_triangles(mesh, phi, t, pieces);
    first[t + 1] = static_cast<Index>(pieces.size() / 9);
    cell_of_piece.resize(first[t + 1], t);
  }
  *n_pieces = first.back();
  std::vector<Index> closest(nv, kNone);
  auto try_cell = [&](Index t, Index w) {
    bool better = false;
    for (Index k = first[t]; k < first[t + 1]; ++k) {
      const double d2 = piece_distance2(&pieces[9 * static_cast<size_t>(k)], mesh.point(w), std::integral_constant<int, 3>());
      if (d2 < best2[w]) best2[w] = d2, closest[w] = k, better = true;
    }
    return better;
  };
  const CellAdjacency adjacency = build_adjacency(mesh.tetrahedra, 4, nv);
  // the cell of a piece and its face neighbours
  auto try_around = [&](Index piece, Index w) {
    const Index t = cell_of_piece[piece];
    bool better = try_cell(t, w);
    for (int f = 0; f < 4; ++f) {
      const Index n = adjacency.neighbor[4 * static_cast<size_t>(t) + f];
      if (n != kNone) better = try_cell(n / 4, w) | better;
    }
    return better;
  };
  for (Index t = 0; t < mesh.n_tetrahedra(); ++t)
    if (first[t + 1] > first[t])
      for (int i = 0; i < 4; ++i) try_around(first[t], mesh.tetrahedra[4 * static_cast<size_t>(t) + i]);
  using Entry = std::pair<double, Index>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  for (Index v = 0; v < nv; ++v)
    if (closest[v] != kNone) queue.push({best2[v], v});
  std::vector<char> settled(nv, 0);
  while (!queue.empty()) {
    const auto [d2, v] = queue.top();
    queue.pop();
    if (settled[v] || d2 > best2[v]) continue;  // a stale entry
    settled[v] = 1;
    for (Index k = offsets[v]; k < offsets[v + 1]; ++k) {
      const Index w = neighbors[k];
      if (!settled[w] && try_around(closest[v], w)) queue.push({best2[w], w});
    }
  }
  std::vector<double> distance(nv);
  for (Index v = 0; v < nv; ++v) distance[v] = std::sqrt(best2[v]);
  return distance;
}
}  // namespace

std::vector<double> zero_triangles(const Mesh& mesh, const std::vector<double>& phi) {
  if (check_size(mesh, phi, "zero_triangles") != 3) throw InputError("", 0, "zero_triangles: needs a tetrahedral mesh");
  std::vector<double> triangles;
  for (Index t = 0; t < mesh.n_tetrahedra(); ++t) append_zero_triangles(mesh, phi, t, triangles);
  return triangles;
}

std::vector<double> distances_to_segments(const Mesh& mesh, const std::vector<double>& segments, double cap) {
  check_cap(cap, "distances_to_segments");
  return capped_distances<2>(mesh, segments, cap);
}

std::vector<double> distances_to_triangles(const Mesh& mesh, const std::vector<double>& triangles, double cap) {
  check_cap(cap, "distances_to_triangles");
  if (mesh.dim != 3) throw InputError("", 0, "distances_to_triangles: needs a mesh of dimension 3");
  return capped_distances<3>(mesh, triangles, cap);
}

Index redistance(const Mesh& mesh, std::vector<double>& phi, double band) {
  const int dim = check_size(mesh, phi, "redistance");
  if (!(band > 0) || !std::isfinite(band)) throw InputError("", 0, "redistance: the band must be a positive length");
  Index pieces = 0;
  std::vector<double> d;
  if (dim == 3) d = propagated_distances(mesh, phi, band, &pieces);
  else {
    const std::vector<double> zero = zero_segments(mesh, phi);
    d = capped_distances<2>(mesh, zero, band);
    pieces = static_cast<Index>(zero.size() / 4);
  }
  for (Index i = 0; i < mesh.n_vertices(); ++i) phi[i] = phi[i] < 0 ? -d[i] : d[i];
  return pieces;
}

double shift_to_area(const Mesh& mesh, std::vector<double>& phi, double area, double band) {
  check_size(mesh, phi, "shift_to_area");
  auto area_at = [&](double c) { return measure_below(mesh, phi, c); };
  // the area decreases as c grows (φ + c < 0 on a smaller set)
  double below = -band, above = band;
  if (!(area_at(below) >= area && area_at(above) <= area)) return 0.0;
  const double tolerance = 1e-12 * std::max(area, 1e-300);
  double c = 0;
  for (int it = 0; it < 200; ++it) {
    c = 0.5 * (below + above);
    const double a = area_at(c);
    if (std::fabs(a - area) <= tolerance) break;
    (a > area ? below : above) = c;
  }
  for (double& f : phi) f += c;
  return c;
}

namespace {

/// shape_error_l1 on a planar mesh, with the sub-triangle size `sample`.
double shape_error_triangles(const Mesh& mesh, const std::vector<double>& phi, const Expression& exact, double sample,
                             int max_subdivision) {
  double error = 0;
  for (Index t = 0; t < mesh.n_triangles(); ++t) {
    const Index* v = &mesh.triangles[3 * static_cast<size_t>(t)];
    const double* p[3] = {mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2])};
    double size = 0;
    for (int k = 0; k < 3; ++k) size = std::max(size, std::hypot(p[(k + 1) % 3][0] - p[k][0], p[(k + 1) % 3][1] - p[k][1]));
    const double centroid[2] = {(p[0][0] + p[1][0] + p[2][0]) / 3, (p[0][1] + p[1][1] + p[2][1]) / 3};
    const Dual2 e = exact.eval(centroid, 2);
    const int negatives = (phi[v[0]] < 0) + (phi[v[1]] < 0) + (phi[v[2]] < 0);
    const bool exact_uncut = std::fabs(e.value) > 2 * size * std::hypot(e.gradient[0], e.gradient[1]);
    if (exact_uncut && (negatives == 0 || negatives == 3)) {
      if ((e.value < 0) != (negatives == 3)) error += triangle_area(mesh, t);
      continue;
    }
    const int n = std::clamp(static_cast<int>(std::ceil(size / sample)), 1, max_subdivision);
    // sub-vertex (i, j), i + j ≤ n: barycentric (1 − (i + j)/n, i/n, j/n)
    auto point = [&](int i, int j) {
      const double b1 = static_cast<double>(i) / n, b2 = static_cast<double>(j) / n, b0 = 1 - b1 - b2;
      ClipPoint q;
      q.x = b0 * p[0][0] + b1 * p[1][0] + b2 * p[2][0];
      q.y = b0 * p[0][1] + b1 * p[1][1] + b2 * p[2][1];
      q.f = b0 * phi[v[0]] + b1 * phi[v[1]] + b2 * phi[v[2]];
      const double xy[2] = {q.x, q.y};
      q.g = exact.value(xy, 2);
      return q;
    };
    std::vector<ClipPoint> row(static_cast<size_t>(n) + 1), next(static_cast<size_t>(n) + 1);
    for (int i = 0; i <= n; ++i) row[i] = point(i, 0);
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i + j + 1 <= n; ++i) next[i] = point(i, j + 1);
      for (int i = 0; i + j < n; ++i) {
        error += symmetric_difference({row[i], row[i + 1], next[i]});
        if (i + j + 1 < n) error += symmetric_difference({row[i + 1], next[i + 1], next[i]});
      }
      std::swap(row, next);
    }
  }
  return error;
}


/// The volume of {f < 0} xor {g < 0} in the cell c, f (vertex values) and g (carried by the
/// points) linear: |f<0| + |g<0| − 2 |f<0 ∧ g<0|, the last by clipping the f part by g.
double symmetric_difference(const TetCell& c, const double f[4], std::vector<TetCell>& scratch_f,
                            std::vector<TetCell>& scratch_g) {
  auto volume_of = [](const std::vector<TetCell>& cells) {
    double v = 0;
    for (const TetCell& t : cells) v += cell_volume(t);
    return v;
  };
  scratch_f.clear();
  negative_part(c, f, scratch_f);
  const double vf = volume_of(scratch_f);
  scratch_g.clear();
  for (const TetCell& t : scratch_f) {
    const double g[4] = {t[0].g, t[1].g, t[2].g, t[3].g};
    negative_part(t, g, scratch_g);
  }
  const double both = volume_of(scratch_g);
  const double g[4] = {c[0].g, c[1].g, c[2].g, c[3].g};
  scratch_g.clear();  // its pieces are summed already: reused for g's own part
  negative_part(c, g, scratch_g);
  return std::max(0.0, vf + volume_of(scratch_g) - 2 * both);
}

/// The midpoint-refined children of a cell (4 corners and the octahedron cut along its diagonal
/// 0–5 of the edge midpoints): 8 tetrahedra of equal volume.
std::array<TetCell, 8> children(const TetCell& c, const double f[4], std::array<std::array<double, 4>, 8>& child_f,
                                const Expression& exact) {
  TetPoint m[6];
  double mf[6];
  const int edge[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  for (int e = 0; e < 6; ++e) {
    const TetPoint &p = c[edge[e][0]], &q = c[edge[e][1]];
    for (int k = 0; k < 3; ++k) m[e].x[k] = 0.5 * (p.x[k] + q.x[k]);
    m[e].g = exact.value(m[e].x, 3);
    mf[e] = 0.5 * (f[edge[e][0]] + f[edge[e][1]]);
  }
  // corners: vertex i with the midpoints of its three edges; octahedron m0..m5 around m0–m5
  const int corner[4][4] = {{-1, 0, 1, 2}, {0, -2, 3, 4}, {1, 3, -3, 5}, {2, 4, 5, -4}};
  const int octa[4][4] = {{0, 5, 1, 2}, {0, 5, 2, 4}, {0, 5, 4, 3}, {0, 5, 3, 1}};
  std::array<TetCell, 8> out;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const int k = corner[i][j];
      out[i][j] = k < 0 ? c[-k - 1] : m[k];
      child_f[i][j] = k < 0 ? f[-k - 1] : mf[k];
    }
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      out[4 + i][j] = m[octa[i][j]];
      child_f[4 + i][j] = mf[octa[i][j]];
    }
  return out;
}

/// shape_error_l1 on a tetrahedral mesh: the cells near either zero set refined `depth` times
/// by midpoints (8^depth sub-tetrahedra, g = exact sampled at their vertices).
double shape_error_tetrahedra(const Mesh& mesh, const std::vector<double>& phi, const Expression& exact, double sample,
                              int max_depth) {
  double error = 0;
  std::vector<TetCell> scratch_f, scratch_g;
  struct Item {
    TetCell c;
    std::array<double, 4> f;
    int depth;
  };
  std::vector<Item> stack;
  for (Index t = 0; t < mesh.n_tetrahedra(); ++t) {
    const Index* v = &mesh.tetrahedra[4 * static_cast<size_t>(t)];
    TetCell c = tet_cell(mesh, t);
    double size = 0, centroid[3] = {0, 0, 0};
    for (int i = 0; i < 4; ++i) {
      for (int j = i + 1; j < 4; ++j)
        size = std::max(size, std::hypot(c[i].x[0] - c[j].x[0], c[i].x[1] - c[j].x[1], c[i].x[2] - c[j].x[2]));
      for (int k = 0; k < 3; ++k) centroid[k] += c[i].x[k] / 4;
    }
    const Dual2 e = exact.eval(centroid, 3);
    const int negatives = (phi[v[0]] < 0) + (phi[v[1]] < 0) + (phi[v[2]] < 0) + (phi[v[3]] < 0);
    const bool exact_uncut = std::fabs(e.value) > 2 * size * std::hypot(e.gradient[0], e.gradient[1], e.gradient[2]);
    if (exact_uncut && (negatives == 0 || negatives == 4)) {
      if ((e.value < 0) != (negatives == 4)) error += tetrahedron_volume(mesh, t);
      continue;
    }
    for (int i = 0; i < 4; ++i) c[i].g = exact.value(c[i].x, 3);
    const int depth = std::clamp(static_cast<int>(std::ceil(std::log2(std::max(1.0, size / sample)))), 0, max_depth);
    stack.push_back({c, {phi[v[0]], phi[v[1]], phi[v[2]], phi[v[3]]}, depth});
    while (!stack.empty()) {
      const Item item = stack.back();
      stack.pop_back();
      if (item.depth == 0) {
        error += symmetric_difference(item.c, item.f.data(), scratch_f, scratch_g);
        continue;
      }
      std::array<std::array<double, 4>, 8> child_f;
      const std::array<TetCell, 8> kids = children(item.c, item.f.data(), child_f, exact);
      for (int k = 0; k < 8; ++k) stack.push_back({kids[k], child_f[k], item.depth - 1});
    }
  }
  return error;
}

}  // namespace

double shape_error_l1(const Mesh& mesh, const std::vector<double>& phi, const Expression& exact,
                      const ShapeErrorOptions& options) {
  const int dim = check_size(mesh, phi, "shape_error_l1");
  double sample = options.sample_size;
  if (!(sample > 0)) {
    double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
    for (int k = 0; k < dim; ++k) lo[k] = hi[k] = mesh.xyz[k];
    for (Index i = 0; i < mesh.n_vertices(); ++i)
      for (int k = 0; k < dim; ++k) {
        lo[k] = std::min(lo[k], mesh.point(i)[k]);
        hi[k] = std::max(hi[k], mesh.point(i)[k]);
      }
    sample = std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]) / (dim == 2 ? 2000 : 400);
  }
  if (dim == 3) return shape_error_tetrahedra(mesh, phi, exact, sample, options.max_depth_3d);
  return shape_error_triangles(mesh, phi, exact, sample, options.max_subdivision);
}

}  // namespace aniso
