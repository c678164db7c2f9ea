#include "fem/transfer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <string>

#include "core/error.hpp"
#include "fem/element.hpp"
#include "fem/mesh_view.hpp"
#include "mesh/hilbert_3d.hpp"
#include "mesh/locate_3d.hpp"

namespace aniso {
namespace {

/// One step of the Hilbert curve as a table: entry (state << 2 | bx << 1 | by) holds the two-bit
/// digit of the quadrant (bx, by) read in the state's frame, and the next state.
///
/// Why a table: the curve's frame in a sub-square is the parent frame composed with a transpose
/// (x ↔ y) or an anti-transpose (x ↔ ~y), and these with the half-turn form the Klein four-group,
/// so the frame is one of 4 states (0 identity, 1 transpose, 2 anti-transpose, 3 half-turn;
/// composing is XOR). Per level: the quadrant in the current frame is (rx, ry); the digit is
/// (3 rx) ^ ry; the lower-left quadrant (ry = 0, rx = 0) transposes, the lower-right (ry = 0,
/// rx = 1) anti-transposes. The table replaces the data-dependent branches of the usual loop.
struct HilbertStep {
  std::uint8_t digit, next;
};
constexpr std::array<HilbertStep, 16> make_hilbert_table() {
  std::array<HilbertStep, 16> t{};
  for (unsigned state = 0; state < 4; ++state)
    for (unsigned bx = 0; bx < 2; ++bx)
      for (unsigned by = 0; by < 2; ++by) {
        const unsigned swap = (state ^ (state >> 1)) & 1u, flip = state >> 1;
        const unsigned rx = (swap ? by : bx) ^ flip, ry = (swap ? bx : by) ^ flip;
        const unsigned change = ry == 0 ? (rx == 1 ? 2u : 1u) : 0u;
        t[state << 2 | bx << 1 | by] = {static_cast<std::uint8_t>((3u * rx) ^ ry),
                                        static_cast<std::uint8_t>(state ^ change)};
      }
  return t;
}
constexpr std::array<HilbertStep, 16> kHilbertTable = make_hilbert_table();

const Mesh& checked_planar(const Mesh& mesh, const char* who) {
  if (fem_detail::fem_dimension(mesh, who) != 2)
    throw InputError(std::string(who) + ": planar triangle meshes only (got a tetrahedral mesh)");
  fem_detail::checked_view<2>(mesh, who);
  return mesh;
}

}  // namespace

std::uint64_t hilbert_index(std::uint32_t x, std::uint32_t y, int bits) {
  std::uint64_t d = 0;
  unsigned state = 0;
  for (int s = bits - 1; s >= 0; --s) {
    const HilbertStep step = kHilbertTable[state << 2 | ((x >> s) & 1u) << 1 | ((y >> s) & 1u)];
    d = d << 2 | step.digit;
    state = step.next;
  }
  return d;
}

std::vector<Index> hilbert_order(const std::vector<double>& xy) {
  const size_t n = xy.size() / 2;
  std::vector<Index> order(n);
  std::iota(order.begin(), order.end(), Index{0});
  if (n < 2) return order;
  double lo[2] = {xy[0], xy[1]}, hi[2] = {xy[0], xy[1]};
  for (size_t i = 0; i < n; ++i)
    for (int a = 0; a < 2; ++a) {
      lo[a] = std::min(lo[a], xy[2 * i + a]);
      hi[a] = std::max(hi[a], xy[2 * i + a]);
    }
  // One scale for both axes keeps the curve's cells square, so a thin domain is still visited
  // along its length rather than in long strides across it.
  const double extent = std::max(hi[0] - lo[0], hi[1] - lo[1]);
  const double scale = extent > 0 ? 65535.0 / extent : 0.0;
  // Key (32 bits) and index (< 2^31) packed in one word: one plain sort, ties in input order.
  std::vector<std::uint64_t> packed(n);
  for (size_t i = 0; i < n; ++i) {
    const double gx = std::clamp((xy[2 * i] - lo[0]) * scale, 0.0, 65535.0);
    const double gy = std::clamp((xy[2 * i + 1] - lo[1]) * scale, 0.0, 65535.0);
    packed[i] = hilbert_index(static_cast<std::uint32_t>(gx), static_cast<std::uint32_t>(gy), 16) << 32 | i;
  }
  std::sort(packed.begin(), packed.end());
  for (size_t i = 0; i < n; ++i) order[i] = static_cast<Index>(packed[i] & 0xffffffffu);
  return order;
}

namespace {
/// The interpolators' check of a field: ncomp ≥ 1 values per vertex of `mesh`.
void check_values(const Mesh& mesh, const std::vector<double>& values, int ncomp) {
  if (ncomp < 1) throw InputError("P1 transfer: ncomp = " + std::to_string(ncomp) + " must be >= 1");
  if (values.size() != static_cast<size_t>(mesh.n_vertices()) * ncomp)
    throw InputError("P1 transfer: " + std::to_string(values.size()) + " values for " +
                     std::to_string(mesh.n_vertices()) + " vertices with " + std::to_string(ncomp) + " components");
}
}  // namespace

P1Interpolator::P1Interpolator(const Mesh& mesh)
    : mesh_(checked_planar(mesh, "P1 interpolation")), locator_(mesh.xyz, mesh.triangles) {}

std::vector<double> P1Interpolator::interpolate(const std::vector<double>& values, int ncomp,
                                                const std::vector<double>& points, const TransferOptions& options,
                                                TransferStats* stats) const {
  check_values(mesh_, values, ncomp);
  if (points.size() % 2 != 0) throw InputError("P1 transfer: odd number of point coordinates");
  const size_t n = points.size() / 2;
  std::vector<Index> order;
  if (options.order == PointOrder::kHilbert) order = hilbert_order(points);
  TransferStats st;
  st.n_points = static_cast<Index>(n);
  std::vector<double> out(n * ncomp);
  Index hint = kNone;
  for (size_t k = 0; k < n; ++k) {
    const size_t i = order.empty() ? k : static_cast<size_t>(order[k]);
    const double* p = &points[2 * i];
    const Location loc = locator_.locate(p, hint);
    ANISO_CHECK(loc.triangle != kNone, "P1 transfer: point location failed");
    hint = loc.triangle;
    const Index* tri = &mesh_.triangles[3 * static_cast<size_t>(loc.triangle)];
    if (!loc.inside) {
      double q[2] = {0, 0};
      for (int j = 0; j < 3; ++j)
        for (int a = 0; a < 2; ++a) q[a] += loc.bary[j] * mesh_.point(tri[j])[a];
      ++st.n_outside;
      st.max_outside_distance = std::max(st.max_outside_distance, std::hypot(p[0] - q[0], p[1] - q[1]));
    }
    double* o = &out[i * ncomp];
    for (int c = 0; c < ncomp; ++c) {
      double s = 0;
      for (int j = 0; j < 3; ++j) s += loc.bary[j] * values[static_cast<size_t>(tri[j]) * ncomp + c];
      o[c] = s;
    }
  }
  if (stats) *stats = st;
  return out;
}

std::vector<Index> positively_oriented_tetrahedra(const Mesh& mesh, const std::string& who) {
  const fem_detail::MeshView<3> m = fem_detail::checked_view<3>(mesh, who);
  std::vector<Index> tets(mesh.tetrahedra);
  for (Index t = 0; t < m.n_cells; ++t) {
    P1Element<3> e;
    if (!make_p1_element<3>(m.xyz, m.cell(t), e))
      throw InputError(who + ": tetrahedron " + std::to_string(t + 1) + " is degenerate");
    if (e.signed_det < 0) std::swap(tets[4 * static_cast<size_t>(t) + 2], tets[4 * static_cast<size_t>(t) + 3]);
  }
  return tets;
}

TetInterpolator::TetInterpolator(const Mesh& mesh)
    : mesh_(mesh), tets_(positively_oriented_tetrahedra(mesh, "P1 interpolation")), locator_(mesh.xyz, tets_) {}

/// The same walk-in-Hilbert-order scheme as the planar interpolation, with the 3D locator.
std::vector<double> TetInterpolator::interpolate(const std::vector<double>& values, int ncomp,
                                                 const std::vector<double>& points, const TransferOptions& options,
                                                 TransferStats* stats) const {
  check_values(mesh_, values, ncomp);
  if (points.size() % 3 != 0) throw InputError("P1 transfer: the number of point coordinates is not a multiple of 3");
  const size_t n = points.size() / 3;
  std::vector<Index> order;
  if (options.order == PointOrder::kHilbert) order = hilbert_order_3d(points.data(), static_cast<Index>(n));
  TransferStats st;
  st.n_points = static_cast<Index>(n);
  std::vector<double> out(n * ncomp);
  Index hint = kNone;
  for (size_t k = 0; k < n; ++k) {
    const size_t i = order.empty() ? k : static_cast<size_t>(order[k]);
    const double* p = &points[3 * i];
    const TetLocation loc = locator_.locate(p, hint);
    ANISO_CHECK(loc.tet != kNone, "P1 transfer: point location failed");
    hint = loc.tet;
    const Index* tet = &tets_[4 * static_cast<size_t>(loc.tet)];
    if (!loc.inside) {
      double q[3] = {0, 0, 0};
      for (int j = 0; j < 4; ++j)
        for (int a = 0; a < 3; ++a) q[a] += loc.bary[j] * mesh_.point(tet[j])[a];
      ++st.n_outside;
      st.max_outside_distance = std::max(st.max_outside_distance, std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]));
    }
    for (int c = 0; c < ncomp; ++c) {
      double s = 0;
      for (int j = 0; j < 4; ++j) s += loc.bary[j] * values[static_cast<size_t>(tet[j]) * ncomp + c];
      out[i * ncomp + c] = s;
    }
  }
  if (stats) *stats = st;
  return out;
}

std::vector<double> transfer_p1(const Mesh& from, const std::vector<double>& values, int ncomp, const Mesh& to,
                                const TransferOptions& options, TransferStats* stats) {
  if (fem_detail::fem_dimension(from, "P1 transfer") == 3) {
    if (to.dim != 3 || to.xyz.size() != static_cast<size_t>(to.n_vertices()) * 3)
      throw InputError("P1 transfer: the target of a tetrahedral transfer must have 3 coordinates per vertex");
    return TetInterpolator(from).interpolate(values, ncomp, to.xyz, options, stats);
  }
  if (to.dim != 2) throw InputError("P1 transfer: the target mesh must be planar (dim 2), got dim " + std::to_string(to.dim));
  if (to.xyz.size() != static_cast<size_t>(to.n_vertices()) * 2)
    throw InputError("P1 transfer: the target mesh has " + std::to_string(to.xyz.size()) + " coordinates for " +
                     std::to_string(to.n_vertices()) + " vertices");
  const P1Interpolator interp(from);
  return interp.interpolate(values, ncomp, to.xyz, options, stats);
}

}  // namespace aniso
