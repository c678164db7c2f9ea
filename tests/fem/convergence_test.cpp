// Manufactured-solution convergence of the P1 solver on uniform refinements of the unit square
// (square_grid n = 8 ... 128) and of the unit cube (cube_grid n = 4 ... 16). The right-hand sides
// are written by hand; a first test checks each against the exact derivatives of the Expression
// (so a wrong hand computation cannot pass as a wrong rate, and vice versa).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "expr/expr.hpp"
#include "fem/norms.hpp"
#include "fem/solve.hpp"
#include "mesh/generate.hpp"

namespace aniso {
namespace {

const char* kU1 = "sin(pi*x)*sin(pi*y)*exp(x)";
// −Δu + (1, 0.5)·∇u + u by hand, with S = sin πx, C = cos πx, s = sin πy, c = cos πy, E = eˣ:
//   u_x = (πC + S) s E, u_xx = (−π²S + 2πC + S) s E, u_y = πS c E, u_yy = −π² S s E
//   f = E [(2π² + 1) S s − π C s + (π/2) S c]
const char* kF1 =
    "exp(x)*((2*pi^2+1)*sin(pi*x)*sin(pi*y) - pi*cos(pi*x)*sin(pi*y) + 0.5*pi*sin(pi*x)*cos(pi*y))";
// μ ∂u/∂n on x = 1 (n = +x) and y = 1 (n = +y), written for any (x, y)
const char* kUx1 = "(pi*cos(pi*x)+sin(pi*x))*sin(pi*y)*exp(x)";
const char* kUy1 = "pi*sin(pi*x)*cos(pi*y)*exp(x)";

// Variable diffusion and non-zero Dirichlet data: u = cos(2x + y) + x², μ = 1 + xy/2,
// β = (1, 0.5), σ = 1. With c = cos(2x+y), s = sin(2x+y): ∇u = (−2s + 2x, −s), Δu = −5c + 2,
// ∇μ = (y/2, x/2), so f = −μΔu − ∇μ·∇u + β·∇u + u
//   = (1 + xy/2)(5c − 2) + ys − xy + xs/2 − 2.5 s + 2x + c + x².
const char* kU3 = "cos(2*x+y) + x^2";
const char* kMu3 = "1 + 0.5*x*y";
const char* kF3 =
    "(1+0.5*x*y)*(5*cos(2*x+y)-2) + y*sin(2*x+y) - x*y + 0.5*x*sin(2*x+y) - 2.5*sin(2*x+y) + 2*x"
    " + cos(2*x+y) + x^2";

// 3D: u = sin(πx) sin(πy) sin(πz), μ = 1, β = (1, 0.5, 0.25), σ = 1:
//   f = 3π² u + π cos(πx) sin(πy) sin(πz) + (π/2) sin(πx) cos(πy) sin(πz)
//       + (π/4) sin(πx) sin(πy) cos(πz) + u
const char* kU4 = "sin(pi*x)*sin(pi*y)*sin(pi*z)";
const char* kF4 =
    "(3*pi^2+1)*sin(pi*x)*sin(pi*y)*sin(pi*z) + pi*cos(pi*x)*sin(pi*y)*sin(pi*z)"
    " + 0.5*pi*sin(pi*x)*cos(pi*y)*sin(pi*z) + 0.25*pi*sin(pi*x)*sin(pi*y)*cos(pi*z)";

/// f = −∇·(μ∇u) + β·∇u + σu from the exact derivatives of the expressions, at x.
double residual_source(const Expression& u, const Expression& mu, const double* beta, double sigma, const double* x,
                       int d) {
  const Dual2 du = u.eval(x, d), dm = mu.eval(x, d);
  const int diag[3] = {0, 2, 5};  // xx, yy, zz in the Sym3 order
  double lap = 0, grad_mu_grad_u = 0, conv = 0;
  for (int a = 0; a < d; ++a) {
    lap += du.hessian[diag[a]];
    grad_mu_grad_u += dm.gradient[a] * du.gradient[a];
    conv += beta[a] * du.gradient[a];
  }
  return -dm.value * lap - grad_mu_grad_u + conv + sigma * du.value;
}

TEST(ManufacturedSources, HandWrittenRightHandSidesMatchTheExactDerivatives) {
  const double beta[3] = {1, 0.5, 0.25};
  const Expression one = Expression::parse("1");
  struct Case {
    const char *u, *mu, *f;
    int d;
  };
  const Case cases[] = {{kU1, "1", kF1, 2}, {kU3, kMu3, kF3, 2}, {kU4, "1", kF4, 3}};
  for (const Case& c : cases) {
    const Expression u = Expression::parse(c.u), mu = Expression::parse(c.mu), f = Expression::parse(c.f);
    for (int i = 0; i < 50; ++i) {
      const double x[3] = {0.013 + 0.019 * i, 0.97 - 0.017 * i, 0.31 + 0.011 * i};
      EXPECT_NEAR(f.value(x, c.d), residual_source(u, mu, beta, 1.0, x, c.d), 1e-11) << c.u;
    }
    // and the Neumann data of case 1 are its derivatives
    if (std::string(c.u) == kU1)
      for (int i = 0; i < 20; ++i) {
        const double x[2] = {0.05 * i, 1.0 - 0.04 * i};
        EXPECT_NEAR(Expression::parse(kUx1).value(x, 2), u.eval(x, 2).gradient[0], 1e-12);
        EXPECT_NEAR(Expression::parse(kUy1).value(x, 2), u.eval(x, 2).gradient[1], 1e-12);
      }
  }
}

struct Level {
  int n;
  double l2, h1;
};

std::vector<Level> refine_2d(const Problem& base, const Expression& exact, const std::vector<int>& ns) {
  std::vector<Level> out;
  for (int n : ns) {
    const Mesh m = square_grid(n, n);
    const Solution s = solve_p1(m, base);
    const ErrorNorms e = p1_error(m, s.u, exact);
    out.push_back({n, e.l2, e.h1_semi});
  }
  return out;
}

/// Prints the table and checks every consecutive observed rate (log2 of the error ratio between
/// n and 2n) within 0.1 of the expected L2 and H1 orders.
void expect_rates(const std::string& name, const std::vector<Level>& lv, double l2_order, double h1_order) {
  for (size_t i = 0; i < lv.size(); ++i) {
    std::printf("[ rates    ] %s n=%4d  L2 %.3e  H1 %.3e", name.c_str(), lv[i].n, lv[i].l2, lv[i].h1);
    if (i > 0) {
      const double r2 = std::log2(lv[i - 1].l2 / lv[i].l2), r1 = std::log2(lv[i - 1].h1 / lv[i].h1);
      std::printf("  rate L2 %.3f  H1 %.3f", r2, r1);
      EXPECT_NEAR(r2, l2_order, 0.1) << name << " L2 rate " << lv[i - 1].n << " -> " << lv[i].n;
      EXPECT_NEAR(r1, h1_order, 0.1) << name << " H1 rate " << lv[i - 1].n << " -> " << lv[i].n;
    }
    std::printf("\n");  // times: bench/fem_bench.cpp (BM_Assemble, BM_Solve)
  }
}

Problem problem_1() {
  Problem p;
  p.mu = 1.0;
  p.beta = {1.0, 0.5};
  p.sigma = 1.0;
  p.f = Expression::parse(kF1);
  return p;
}

TEST(Convergence, DirichletOnAllSides) {
  Problem p = problem_1();
  for (int ref = 1; ref <= 4; ++ref) p.bcs.push_back(BoundaryCondition::dirichlet(ref, Expression::parse(kU1)));
  const auto lv = refine_2d(p, Expression::parse(kU1), {8, 16, 32, 64, 128});
  expect_rates("dirichlet", lv, 2.0, 1.0);
}

TEST(Convergence, NeumannOnTwoSides) {
  Problem p = problem_1();
  p.bcs = {BoundaryCondition::dirichlet(1, Expression::parse(kU1)),
           BoundaryCondition::neumann(2, Expression::parse(kUx1)),
           BoundaryCondition::neumann(3, Expression::parse(kUy1)),
           BoundaryCondition::dirichlet(4, Expression::parse(kU1))};
  const auto lv = refine_2d(p, Expression::parse(kU1), {8, 16, 32, 64, 128});
  expect_rates("neumann", lv, 2.0, 1.0);
}

TEST(Convergence, VariableDiffusionAndNonZeroDirichletData) {
  Problem p;
  p.mu = Expression::parse(kMu3);
  p.beta = {1.0, 0.5};
  p.sigma = 1.0;
  p.f = Expression::parse(kF3);
  for (int ref = 1; ref <= 4; ++ref) p.bcs.push_back(BoundaryCondition::dirichlet(ref, Expression::parse(kU3)));
  const auto lv = refine_2d(p, Expression::parse(kU3), {8, 16, 32, 64, 128});
  expect_rates("variable-mu", lv, 2.0, 1.0);
}

TEST(Convergence, TetrahedraDirichlet) {
  Problem p;
  p.beta = {1.0, 0.5, 0.25};
  p.sigma = 1.0;
  p.f = Expression::parse(kF4);
  for (int ref = 1; ref <= 6; ++ref) p.bcs.push_back(BoundaryCondition::dirichlet(ref, 0.0));
  const Expression exact = Expression::parse(kU4);
  std::vector<Level> lv;
  for (int n : {4, 8, 16}) {
    const Mesh m = cube_grid(n, n, n);
    const Solution s = solve_p1(m, p);
    const ErrorNorms e = p1_error(m, s.u, exact);
    lv.push_back({n, e.l2, e.h1_semi});
  }
  // The coarsest pair is pre-asymptotic in 3D (n = 4 has 27 interior vertices): the rate 8 -> 16
  // only. (n = 32 passes too, L2 1.989 and H1 0.995, but SparseLU takes 13 s on its 30k unknowns.)
  expect_rates("tetrahedra", std::vector<Level>(lv.begin() + 1, lv.end()), 2.0, 1.0);
}

}  // namespace
}  // namespace aniso
