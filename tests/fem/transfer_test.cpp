// P1 transfer between planar meshes (and tetrahedral ones, last tests): exact for linear fields on random adapted-like meshes
// (graded, random diagonals, jittered, boundary vertices slid along the sides, points a round-off
// outside), identity on the same mesh, non-convex domains, order independence, bad input.
#include "fem/transfer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/error.hpp"
#include "fem_test_util.hpp"
#include "fixtures.hpp"
#include "mesh/adjacency.hpp"
#include "mesh/check.hpp"
#include "mesh/generate.hpp"

namespace aniso {
namespace {

using fem_testing::adapted_like;
using fem_testing::layer_grading;

double linear_a(const double* x) { return 0.3 + 2.0 * x[0] - 5.0 * x[1]; }
double linear_b(const double* x) { return -1.0 + 1e3 * x[0] + 7.0 * x[1]; }

std::vector<double> two_linear_fields(const Mesh& m) {
  std::vector<double> v(2 * static_cast<size_t>(m.n_vertices()));
  for (Index i = 0; i < m.n_vertices(); ++i) {
    v[2 * i] = linear_a(m.point(i));
    v[2 * i + 1] = linear_b(m.point(i));
  }
  return v;
}

/// Moves every `stride`-th boundary vertex of the unit square one or a few ulps outside,
/// returns how many were moved.
Index push_boundary_outside(Mesh& m, int stride) {
  Index moved = 0, k = 0;
  for (Index v = 0; v < m.n_vertices(); ++v) {
    double* x = m.point(v);
    const bool on = x[0] == 0 || x[0] == 1 || x[1] == 0 || x[1] == 1;
    if (!on || (k++ % stride) != 0) continue;
    for (int a = 0; a < 2; ++a) {
      if (x[a] == 0.0) x[a] = -1e-16 * (1 + moved % 3);
      if (x[a] == 1.0) x[a] = 1.0 + 2.3e-16 * (1 + moved % 3);
    }
    ++moved;
  }
  return moved;
}

TEST(Transfer, LinearFieldsAreExactOnAdaptedLikeMeshes) {
  const Mesh from = adapted_like(60, 45, 0.2, 1, layer_grading(50), [](double t) { return t * t * (3 - 2 * t); });
  ASSERT_TRUE(check_mesh(from).ok());
  for (unsigned seed : {2u, 3u, 4u}) {
    Mesh to = adapted_like(77 + seed, 51, 0.2, seed, [](double t) { return std::sqrt(t); }, layer_grading(200));
    const Index outside = push_boundary_outside(to, 3);
    TransferStats st;
    const std::vector<double> out = transfer_p1(from, two_linear_fields(from), 2, to, {}, &st);
    double err_a = 0, err_b = 0;
    for (Index v = 0; v < to.n_vertices(); ++v) {
      err_a = std::max(err_a, std::abs(out[2 * v] - linear_a(to.point(v))));
      err_b = std::max(err_b, std::abs(out[2 * v + 1] - linear_b(to.point(v))) / 1e3);
    }
    EXPECT_LT(err_a, 1e-13) << "seed " << seed;
    EXPECT_LT(err_b, 1e-13) << "seed " << seed << " (relative to the gradient 1e3)";
    EXPECT_EQ(st.n_points, to.n_vertices());
    EXPECT_EQ(st.n_outside, outside);
    EXPECT_LT(st.max_outside_distance, 1e-15);
    std::printf("[ transfer ] seed %u: %lld points, %lld a round-off outside, max error %.1e / %.1e\n", seed,
                static_cast<long long>(st.n_points), static_cast<long long>(st.n_outside), err_a, err_b);
  }
}

TEST(Transfer, SameMeshIsTheIdentityBitForBit) {
  const Mesh m = adapted_like(25, 31, 0.2, 9, layer_grading(20));
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double> values(m.n_vertices());
  for (double& v : values) v = u(rng);
  EXPECT_EQ(transfer_p1(m, values, 1, m), values);
}

TEST(Transfer, AnyVisitingOrderGivesTheSameValues) {
  const Mesh from = adapted_like(30, 30, 0.2, 5);
  Mesh to = adapted_like(41, 37, 0.2, 6);
  // shuffle the target numbering: the given order is then incoherent
  std::vector<Index> perm(to.n_vertices());
  for (Index i = 0; i < to.n_vertices(); ++i) perm[i] = i;
  std::shuffle(perm.begin(), perm.end(), std::mt19937(1));
  std::vector<double> xy(to.xyz.size());
  for (Index i = 0; i < to.n_vertices(); ++i)
    for (int a = 0; a < 2; ++a) xy[2 * i + a] = to.xyz[2 * perm[i] + a];
  std::vector<double> f(from.n_vertices());
  for (Index v = 0; v < from.n_vertices(); ++v) f[v] = std::sin(7 * from.point(v)[0]) * from.point(v)[1];
  const P1Interpolator interp(from);
  const std::vector<double> h = interp.interpolate(f, 1, xy, {PointOrder::kHilbert});
  const std::vector<double> g = interp.interpolate(f, 1, xy, {PointOrder::kGiven});
  for (size_t i = 0; i < h.size(); ++i) EXPECT_NEAR(h[i], g[i], 1e-15);
}

/// The unit square minus its upper-right quarter (an L), boundary edges from the adjacency, ref 1.
Mesh l_shape(int n) {
  const Mesh sq = square_grid(n, n);
  Mesh m;
  m.dim = 2;
  m.xyz = sq.xyz;
  m.vertex_ref = sq.vertex_ref;
  m.vertex_tags = sq.vertex_tags;
  for (Index t = 0; t < sq.n_triangles(); ++t) {
    const Index* v = &sq.triangles[3 * t];
    double c[2] = {0, 0};
    for (int k = 0; k < 3; ++k)
      for (int a = 0; a < 2; ++a) c[a] += sq.point(v[k])[a] / 3;
    if (c[0] > 0.5 && c[1] > 0.5) continue;
    m.add_triangle(v[0], v[1], v[2]);
  }
  const CellAdjacency adj = build_adjacency(m.triangles, 3, m.n_vertices());
  for (Index t = 0; t < m.n_triangles(); ++t)
    for (int i = 0; i < 3; ++i)
      if (adj.neighbor[3 * t + i] == kNone) m.add_edge(m.triangles[3 * t + (i + 1) % 3], m.triangles[3 * t + (i + 2) % 3], 1);
  return m;
}

TEST(Transfer, NonConvexDomainAndPointsInItsPocket) {
  const Mesh from = l_shape(16);
  MeshCheckOptions opt;
  opt.allow_unused_vertices = true;  // the removed quarter's inner vertices
  ASSERT_TRUE(check_mesh(from, opt).ok()) << check_mesh(from, opt).summary();
  // Points across the L (the walk from one arm to the other meets the re-entrant corner) and
  // two in the missing quarter.
  std::vector<double> pts;
  for (int i = 0; i <= 40; ++i) {
    const double t = i / 40.0;
    pts.insert(pts.end(), {0.95, 0.45 * t, 0.45 * t, 0.95});  // alternate arms: long walks
  }
  pts.insert(pts.end(), {0.8, 0.6, 0.6, 0.9});
  std::vector<double> f(from.n_vertices());
  for (Index v = 0; v < from.n_vertices(); ++v) f[v] = linear_a(from.point(v));
  const P1Interpolator interp(from);
  TransferStats st;
  const std::vector<double> out = interp.interpolate(f, 1, pts, {PointOrder::kGiven}, &st);
  const size_t n = pts.size() / 2;
  for (size_t i = 0; i + 2 < n; ++i) EXPECT_NEAR(out[i], linear_a(&pts[2 * i]), 1e-13) << i;
  // outside points take the value at their closest point of the L: (0.8, 0.5) and (0.5, 0.9)
  const double q1[2] = {0.8, 0.5}, q2[2] = {0.5, 0.9};
  EXPECT_NEAR(out[n - 2], linear_a(q1), 1e-13);
  EXPECT_NEAR(out[n - 1], linear_a(q2), 1e-13);
  EXPECT_EQ(st.n_outside, 2);
  EXPECT_NEAR(st.max_outside_distance, 0.1, 1e-14);
}

/// Distance from p to the segment ab.
double segment_distance(const double* p, const double* a, const double* b) {
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double t = std::clamp(((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
  return std::hypot(a[0] + t * dx - p[0], a[1] + t * dy - p[1]);
}

/// A square_grid(nx, ny) rotated by `degrees` about the origin.
Mesh rotated_grid(int nx, int ny, double degrees) {
  Mesh m = square_grid(nx, ny);
  const double r = degrees * std::acos(-1.0) / 180, c = std::cos(r), s = std::sin(r);
  for (Index v = 0; v < m.n_vertices(); ++v) {
    double* p = m.point(v);
    const double x = p[0], y = p[1];
    p[0] = c * x - s * y;
    p[1] = s * x + c * y;
  }
  return m;
}

// Regression: the locator's bucket grid used buckets of the mean triangle area, so stretched
// triangles at an angle were listed in ~aspect-ratio buckets each (430 MB for 200k triangles of
// aspect 1000 at 45°). Buckets now follow the mean bounding box; the fallback search must still
// return the closest point of the mesh, checked here against brute force.
TEST(Transfer, ClosestPointFallbackOnStretchedRotatedMeshes) {
  const Mesh m = rotated_grid(4, 1500, 30);  // aspect 375
  const P1Interpolator interp(m);
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int k = 0; k < 200; ++k) {
    const double p[2] = {u(rng), u(rng) + 0.5};
    const Location loc = interp.locate(p, kNone);
    ASSERT_NE(loc.triangle, kNone);
    double q[2] = {0, 0};
    for (int j = 0; j < 3; ++j)
      for (int a = 0; a < 2; ++a) q[a] += loc.bary[j] * m.point(m.triangles[3 * loc.triangle + j])[a];
    double best = loc.inside ? 0.0 : 1e300;
    if (!loc.inside)
      for (Index e = 0; e < m.n_edges(); ++e)  // outside: the closest point is on the boundary
        best = std::min(best, segment_distance(p, m.point(m.edges[2 * e]), m.point(m.edges[2 * e + 1])));
    EXPECT_NEAR(std::hypot(q[0] - p[0], q[1] - p[1]), best, 1e-12) << "point " << k;
  }
  // and linear fields stay exact through that fallback for points a round-off outside
  Mesh to = rotated_grid(7, 900, 30);
  std::vector<double> f(m.n_vertices());
  for (Index v = 0; v < m.n_vertices(); ++v) f[v] = linear_a(m.point(v));
  TransferStats st;
  const std::vector<double> out = transfer_p1(m, f, 1, to, {}, &st);
  for (Index v = 0; v < to.n_vertices(); ++v) EXPECT_NEAR(out[v], linear_a(to.point(v)), 1e-13);
  EXPECT_GT(st.n_outside, 0);  // rotated boundaries: many vertices land a round-off outside
  EXPECT_LT(st.max_outside_distance, 1e-15);
}

TEST(Transfer, HilbertIndexWalksEdgeAdjacentCells) {
  for (int bits = 1; bits <= 6; ++bits) {
    const std::uint32_t side = 1u << bits;
    std::vector<int> cell_of(side * side, -1);  // index -> x * side + y
    for (std::uint32_t x = 0; x < side; ++x)
      for (std::uint32_t y = 0; y < side; ++y) {
        const std::uint64_t d = hilbert_index(x, y, bits);
        ASSERT_LT(d, side * side);
        ASSERT_EQ(cell_of[d], -1) << "bits " << bits << ": index " << d << " taken twice";
        cell_of[d] = static_cast<int>(x * side + y);
      }
    EXPECT_EQ(cell_of.front(), 0);                                  // starts at (0, 0)
    EXPECT_EQ(cell_of.back(), static_cast<int>((side - 1) * side));  // ends at (side − 1, 0)
    for (size_t d = 1; d < cell_of.size(); ++d) {
      const int ax = cell_of[d - 1] / side, ay = cell_of[d - 1] % side;
      const int bx = cell_of[d] / side, by = cell_of[d] % side;
      ASSERT_EQ(std::abs(ax - bx) + std::abs(ay - by), 1) << "bits " << bits << " at " << d;
    }
  }
}

TEST(Transfer, HilbertOrderIsAPermutationAndShortensTheTour) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(0, 1);
  const int n = 20000;
  std::vector<double> xy(2 * n);
  for (double& c : xy) c = u(rng);
  const std::vector<Index> order = hilbert_order(xy);
  std::vector<Index> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < n; ++i) ASSERT_EQ(sorted[i], i);
  double tour = 0;
  for (int i = 1; i < n; ++i)
    tour += std::hypot(xy[2 * order[i]] - xy[2 * order[i - 1]], xy[2 * order[i] + 1] - xy[2 * order[i - 1] + 1]);
  // A random order has tour ≈ 0.52 n; a space-filling curve O(√n) (≈ 0.9 √n for the Hilbert curve).
  std::printf("[ hilbert  ] tour length %.1f for %d uniform points (sqrt n = %.1f)\n", tour, n, std::sqrt(n * 1.0));
  EXPECT_LT(tour, 1.5 * std::sqrt(static_cast<double>(n)));
}

/// testing::jiggled_cube with every third tetrahedron listed with negative orientation.
Mesh half_flipped(Mesh m) {
  for (Index t = 0; t < m.n_tetrahedra(); t += 3) std::swap(m.tetrahedra[4 * t], m.tetrahedra[4 * t + 1]);
  return m;
}

TEST(Transfer, TetrahedraLinearFieldsAreExactEitherOrientation) {
  // Why both orientations: the 3D locator walks positively oriented tetrahedra only, and a mesh
  // read from a file may list them either way.
  const Mesh from = half_flipped(testing::jiggled_cube(5, 7)), to = testing::jiggled_cube(7, 11);
  std::vector<double> values(2 * static_cast<size_t>(from.n_vertices()));
  auto fa = [](const double* x) { return 0.3 + 2.0 * x[0] - 5.0 * x[1] + 4.0 * x[2]; };
  auto fb = [](const double* x) { return -1.0 + 1e3 * x[2] + 7.0 * x[1]; };
  for (Index v = 0; v < from.n_vertices(); ++v) {
    values[2 * v] = fa(from.point(v));
    values[2 * v + 1] = fb(from.point(v));
  }
  TransferStats st;
  const std::vector<double> out = transfer_p1(from, values, 2, to, {}, &st);
  ASSERT_EQ(out.size(), 2 * static_cast<size_t>(to.n_vertices()));
  double worst_a = 0, worst_b = 0;
  for (Index v = 0; v < to.n_vertices(); ++v) {
    worst_a = std::max(worst_a, std::abs(out[2 * v] - fa(to.point(v))));
    worst_b = std::max(worst_b, std::abs(out[2 * v + 1] - fb(to.point(v))) / 1e3);
  }
  EXPECT_LT(worst_a, 1e-12);
  EXPECT_LT(worst_b, 1e-12);
  EXPECT_EQ(st.n_points, to.n_vertices());
  EXPECT_LE(st.max_outside_distance, 1e-14);
  // the same mesh: the identity, in any visiting order
  EXPECT_EQ(transfer_p1(from, values, 2, from, {PointOrder::kGiven}), transfer_p1(from, values, 2, from));
  for (size_t i = 0; i < values.size(); ++i)
    ASSERT_NEAR(transfer_p1(from, values, 2, from)[i], values[i], 1e-12 * (1 + std::abs(values[i])));
}

TEST(Transfer, BadInputIsRefused) {
  const Mesh m = square_grid(2, 2);
  EXPECT_THROW(transfer_p1(m, std::vector<double>(9), 0, m), InputError);
  EXPECT_THROW(transfer_p1(m, std::vector<double>(8), 1, m), InputError);
  EXPECT_THROW(transfer_p1(m, std::vector<double>(9), 2, m), InputError);
  const Mesh cube = cube_grid(1, 1, 1);
  EXPECT_THROW(transfer_p1(cube, std::vector<double>(8), 1, m), InputError);
  EXPECT_THROW(transfer_p1(m, std::vector<double>(9), 1, cube), InputError);
  EXPECT_THROW(transfer_p1(cube, std::vector<double>(7), 1, cube), InputError);
  EXPECT_THROW(transfer_p1(cube, std::vector<double>(8), 0, cube), InputError);
}

}  // namespace
}  // namespace aniso
