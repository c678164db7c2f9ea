#include "metric/eigen.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "metric_test_util.hpp"

namespace aniso {
namespace {

using testing::compose;
using testing::random_rotation;
using testing::random_spd;
using testing::rel_diff;

/// Largest |v_i·v_j − δ_ij|.
template <int D>
double orthonormality_error(const SymEigen<D>& e) {
  double err = 0;
  for (int i = 0; i < D; ++i)
    for (int j = 0; j < D; ++j) err = std::max(err, std::fabs(dot(e.vectors[i], e.vectors[j]) - (i == j)));
  return err;
}

/// Largest ‖M v − λ v‖ / ‖M‖ over the pairs.
template <int D>
double residual(const Sym<D>& m, const SymEigen<D>& e) {
  double err = 0;
  for (int k = 0; k < D; ++k) {
    Vec<D> r;
    for (int i = 0; i < D; ++i) {
      double s = 0;
      for (int j = 0; j < D; ++j) s += m(i, j) * e.vectors[k][j];
      r[i] = s - e.values[k] * e.vectors[k][i];
    }
    err = std::max(err, norm(r) / testing::frob(m));
  }
  return err;
}

template <int D>
void expect_good_decomposition(const Sym<D>& m, double tol = 1e-14) {
  const SymEigen<D> e = sym_eigen(m);
  for (int k = 0; k + 1 < D; ++k) EXPECT_LE(e.values[k], e.values[k + 1]);
  EXPECT_LT(orthonormality_error(e), 1e-14);
  EXPECT_LT(rel_diff(sym_from_eigen(e), m), tol);
  EXPECT_LT(residual(m, e), tol);
}

template <int D>
void random_spd_case(unsigned seed, double lo, double hi) {
  std::mt19937 rng(seed);
  for (int trial = 0; trial < 2000; ++trial) {
    const Sym<D> m = random_spd<D>(rng, lo, hi);
    expect_good_decomposition(m);
  }
}

TEST(SymEigen2, RandomSpd) { random_spd_case<2>(1, 1e-3, 1e3); }
TEST(SymEigen3, RandomSpd) { random_spd_case<3>(2, 1e-3, 1e3); }
TEST(SymEigen2, RandomHighlyAnisotropic) { random_spd_case<2>(3, 1e-8, 1e8); }
TEST(SymEigen3, RandomHighlyAnisotropic) { random_spd_case<3>(4, 1e-8, 1e8); }

template <int D>
void random_eigenvalues_recovered(unsigned seed) {
  // Eigenvalues of moderate spread come back to a few ulps of ‖M‖.
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.1, 10.0);
  for (int trial = 0; trial < 1000; ++trial) {
    std::array<double, D> v;
    for (double& x : v) x = u(rng);
    std::sort(v.begin(), v.end());
    const SymEigen<D> e = sym_eigen(compose<D>(v, random_rotation<D>(rng)));
    for (int k = 0; k < D; ++k) EXPECT_NEAR(e.values[k], v[k], 1e-14 * v[D - 1]);
  }
}
TEST(SymEigen2, EigenvaluesRecovered) { random_eigenvalues_recovered<2>(5); }
TEST(SymEigen3, EigenvaluesRecovered) { random_eigenvalues_recovered<3>(6); }

TEST(SymEigen2, Diagonal) {
  const SymEigen<2> e = sym_eigen(Sym2{{3.0, 0.0, 0.5}});
  EXPECT_EQ(e.values[0], 0.5);
  EXPECT_EQ(e.values[1], 3.0);
  EXPECT_EQ(std::fabs(e.vectors[0][1]), 1.0);
  EXPECT_EQ(std::fabs(e.vectors[1][0]), 1.0);
}

TEST(SymEigen3, Diagonal) {
  Sym3 m;
  m(0, 0) = 2.0;
  m(1, 1) = 7.0;
  m(2, 2) = 0.25;
  const SymEigen<3> e = sym_eigen(m);
  EXPECT_EQ(e.values[0], 0.25);
  EXPECT_EQ(e.values[1], 2.0);
  EXPECT_EQ(e.values[2], 7.0);
  EXPECT_EQ(std::fabs(e.vectors[0][2]), 1.0);
  EXPECT_EQ(std::fabs(e.vectors[1][0]), 1.0);
  EXPECT_EQ(std::fabs(e.vectors[2][1]), 1.0);
}

// Regression: an isotropic 400 I plus an off-diagonal of 1e-174 (the interface term of a level
// set metric far from its interface) gave NaN vectors, the squares in norm() underflowing to 0.
TEST(SymEigen2, TinyOffDiagonalOnEqualDiagonalStaysFinite) {
  for (double tiny : {1e-174, 1e-200, 1e-310}) {
    const SymEigen<2> e = sym_eigen(Sym2{{400.0, tiny, 400.0}});
    for (int k = 0; k < 2; ++k) {
      EXPECT_DOUBLE_EQ(e.values[k], 400.0) << tiny;
      // unit to 1e-13: a subnormal 1e-310 carries only ~14 digits itself
      EXPECT_NEAR(std::hypot(e.vectors[k][0], e.vectors[k][1]), 1.0, 1e-13) << tiny;
    }
    const Sym2 back = sym_from_eigen(e);
    for (int k = 0; k < 3; ++k) EXPECT_TRUE(std::isfinite(back.m[k])) << tiny;
    Sym3 m = Sym3::identity(400.0);
    m(1, 0) = tiny;
    m(2, 1) = tiny;
    const SymEigen<3> f = sym_eigen(m);
    for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(f.values[k], 400.0) << tiny;
  }
}

// A diagonal nearly singular metric (aspect ratio 1e6 in sizes) must keep its small eigenvalue
// to full relative precision: sizes are 1/sqrt(λ), so an absolute error of ε‖M‖ on λmin would
// be a relative error of 1e-4 on the largest size.
TEST(SymEigen2, DiagonalNearlySingularKeepsRelativePrecision) {
  for (double small : {1e-3, 1e-6, 1e-7, 1e-9, 1e-12}) {
    const SymEigen<2> e = sym_eigen(Sym2{{1.0, 0.0, small}});
    EXPECT_NEAR(e.values[0], small, 4e-16 * small) << small;
    EXPECT_EQ(e.values[1], 1.0);
    const SymEigen<2> f = sym_eigen(Sym2{{small, 0.0, 1.0}});
    EXPECT_NEAR(f.values[0], small, 4e-16 * small) << small;
  }
}

TEST(SymEigen3, DiagonalNearlySingularKeepsRelativePrecision) {
  for (double small : {1e-3, 1e-7, 1e-12}) {
    Sym3 m;
    m(0, 0) = 1.0;
    m(1, 1) = small;
    m(2, 2) = 0.5;
    const SymEigen<3> e = sym_eigen(m);
    EXPECT_EQ(e.values[0], small);
  }
}

TEST(SymEigen2, NearlySingularRotated) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 500; ++trial) {
    const Sym2 m = compose<2>({1e-12, 1.0}, random_rotation<2>(rng));
    expect_good_decomposition(m);
    const SymEigen<2> e = sym_eigen(m);
    EXPECT_NEAR(e.values[0], 1e-12, 1e-15);  // absolute: the input entries carry ε‖M‖
  }
}

TEST(SymEigen3, NearlySingularRotated) {
  std::mt19937 rng(8);
  for (int trial = 0; trial < 500; ++trial) {
    const Sym3 m = compose<3>({1e-12, 1e-6, 1.0}, random_rotation<3>(rng));
    expect_good_decomposition(m);
    const SymEigen<3> e = sym_eigen(m);
    EXPECT_NEAR(e.values[0], 1e-12, 1e-15);
    EXPECT_NEAR(e.values[1], 1e-6, 1e-15);
  }
}

TEST(SymEigen2, EqualEigenvalues) {
  const SymEigen<2> e = sym_eigen(Sym2{{4.0, 0.0, 4.0}});
  EXPECT_EQ(e.values[0], 4.0);
  EXPECT_EQ(e.values[1], 4.0);
  EXPECT_LT(orthonormality_error(e), 1e-15);
  std::mt19937 rng(9);
  for (int trial = 0; trial < 500; ++trial) {
    const Sym2 m = compose<2>({2.5, 2.5}, random_rotation<2>(rng));
    expect_good_decomposition(m);
    const SymEigen<2> f = sym_eigen(m);
    EXPECT_NEAR(f.values[0], 2.5, 1e-14);
    EXPECT_NEAR(f.values[1], 2.5, 1e-14);
  }
}

TEST(SymEigen3, DoubleEigenvalue) {
  std::mt19937 rng(10);
  for (int trial = 0; trial < 500; ++trial) {
    for (auto v : {std::array<double, 3>{1.0, 1.0, 3.0}, std::array<double, 3>{0.2, 5.0, 5.0}}) {
      const Sym3 m = compose<3>(v, random_rotation<3>(rng));
      expect_good_decomposition(m);
      const SymEigen<3> e = sym_eigen(m);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(e.values[k], v[k], 1e-14 * v[2]);
    }
  }
}

TEST(SymEigen3, TripleEigenvalue) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const Sym3 m = compose<3>({1.5, 1.5, 1.5}, random_rotation<3>(rng));
    expect_good_decomposition(m);
    const SymEigen<3> e = sym_eigen(m);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(e.values[k], 1.5, 1e-14);
  }
  const SymEigen<3> e = sym_eigen(Sym3::identity(2.0));
  for (int k = 0; k < 3; ++k) EXPECT_EQ(e.values[k], 2.0);
  EXPECT_EQ(orthonormality_error(e), 0.0);
}

TEST(SymEigen3, NearlyRepeatedEigenvalues) {
  std::mt19937 rng(12);
  for (int trial = 0; trial < 500; ++trial) {
    const Sym3 m = compose<3>({1.0, 1.0 + 1e-9, 1.0 + 2e-9}, random_rotation<3>(rng));
    expect_good_decomposition(m);
  }
}

TEST(SymEigen, ZeroMatrix) {
  const SymEigen<2> e2 = sym_eigen(Sym2{});
  EXPECT_EQ(e2.values[0], 0.0);
  EXPECT_EQ(e2.values[1], 0.0);
  const SymEigen<3> e3 = sym_eigen(Sym3{});
  for (int k = 0; k < 3; ++k) EXPECT_EQ(e3.values[k], 0.0);
  EXPECT_LT(orthonormality_error(e3), 1e-15);
}

TEST(SymEigen, IndefiniteMatrices) {
  expect_good_decomposition(Sym2{{1.0, 2.0, -3.0}});
  const SymEigen<2> e = sym_eigen(Sym2{{0.0, 1.0, 0.0}});
  EXPECT_NEAR(e.values[0], -1.0, 1e-15);
  EXPECT_NEAR(e.values[1], 1.0, 1e-15);
  Sym3 m{{0.0, 1.0, 0.0, 2.0, -1.0, -4.0}};
  expect_good_decomposition(m);
}

TEST(SymApply, SquareOfSqrtIsIdentityMap) {
  std::mt19937 rng(13);
  for (int trial = 0; trial < 200; ++trial) {
    const Sym3 m = random_spd<3>(rng);
    const Sym3 sq = sym_apply(m, [](double x) { return x * x; });
    const Sym3 back = sym_apply(sq, [](double x) { return std::sqrt(x); });
    // The square has condition 1e8: its small eigenvalue carries ε·1e4, i.e. 1e-12 after sqrt.
    EXPECT_LT(rel_diff(back, m), 1e-12);
  }
}

}  // namespace
}  // namespace aniso
