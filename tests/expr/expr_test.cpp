#include "expr/expr.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace aniso {
namespace {

double val(const std::string& s, double x = 0, double y = 0, double z = 0) {
  const double p[3] = {x, y, z};
  return Expression::parse(s).value(p);
}

Dual2 dual(const Expression& e, double x, double y, double z) {
  const double p[3] = {x, y, z};
  return e.eval(p);
}

/// |a - b| <= tol * max(1, |b|)
void expect_rel(double a, double b, double tol, const std::string& what) {
  EXPECT_LE(std::fabs(a - b), tol * std::max(1.0, std::fabs(b))) << what << ": got " << a << ", want " << b;
}

void expect_dual(const Dual2& d, double v, const std::array<double, 3>& g, const std::array<double, 6>& h,
                 double tol) {
  expect_rel(d.value, v, tol, "value");
  for (int i = 0; i < 3; ++i) expect_rel(d.gradient[i], g[i], tol, "gradient " + std::to_string(i));
  for (int s = 0; s < 6; ++s) expect_rel(d.hessian[s], h[s], tol, "hessian " + std::to_string(s));
}

TEST(ExprPrecedence, ArithmeticFollowsMathConventions) {
  EXPECT_EQ(val("-x^2", 3), -9);
  EXPECT_EQ(val("-2^2"), -4);
  EXPECT_EQ(val("(-2)^2"), 4);
  EXPECT_EQ(val("2^3^2"), 512);  // right-associative
  EXPECT_EQ(val("2**3**2"), 512);
  EXPECT_EQ(val("2^-1"), 0.5);
  EXPECT_EQ(val("2^-x^2", 1), 0.5);  // 2^(-(x^2))
  EXPECT_EQ(val("1-2-3"), -4);       // left-associative
  EXPECT_EQ(val("8/4/2"), 1);
  EXPECT_EQ(val("2*3+4*5"), 26);
  EXPECT_EQ(val("2+3*4^2"), 50);
  EXPECT_EQ(val("--x", 2), 2);
  EXPECT_EQ(val("+x - -y", 2, 3), 5);
  EXPECT_EQ(val("x*-y", 2, 3), -6);
  EXPECT_EQ(val(" 1.5e1 + .5 + 2. "), 17.5);
  EXPECT_EQ(val("1E-2*100"), 1);
}

TEST(ExprPrecedence, ComparisonsLogicAndConditionals) {
  EXPECT_EQ(val("1+2 < 4"), 1);  // + binds tighter than <
  EXPECT_EQ(val("2 <= 2"), 1);
  EXPECT_EQ(val("2 > 3"), 0);
  EXPECT_EQ(val("x >= 1", 1), 1);
  EXPECT_EQ(val("x == 1", 1), 1);
  EXPECT_EQ(val("x != 1", 1), 0);
  EXPECT_EQ(val("!0 + 1"), 2);
  EXPECT_EQ(val("1 || 0 && 0"), 1);  // && binds tighter than ||
  EXPECT_EQ(val("(1 || 0) && 0"), 0);
  EXPECT_EQ(val("x < 0 ? 10 : 20", -1), 10);
  EXPECT_EQ(val("x < 0 ? 10 : 20", 1), 20);
  EXPECT_EQ(val("0 ? 1 : 0 ? 2 : 3"), 3);  // right-associative
  EXPECT_EQ(val("1 ? 0 ? 5 : 6 : 7"), 6);
  EXPECT_EQ(val("if(x > 0, 1, 2) + 1", -1), 3);
  // The branch not taken is not evaluated: no NaN leaks from sqrt(-1).
  EXPECT_EQ(val("x < 0 ? 0 : sqrt(x)", -1), 0);
}

TEST(ExprValues, FunctionsAndConstants) {
  EXPECT_DOUBLE_EQ(val("pi"), M_PI);
  EXPECT_DOUBLE_EQ(val("e"), M_E);
  EXPECT_DOUBLE_EQ(val("log(e)"), 1);
  EXPECT_DOUBLE_EQ(val("ln(e^2)"), 2);
  EXPECT_DOUBLE_EQ(val("log10(1000)"), 3);
  EXPECT_DOUBLE_EQ(val("atan2(1, -1)"), 0.75 * M_PI);
  EXPECT_DOUBLE_EQ(val("hypot(3, 4)"), 5);
  EXPECT_DOUBLE_EQ(val("pow(2, 10)"), 1024);
  EXPECT_EQ(val("min(3, x, 2)", 1), 1);
  EXPECT_EQ(val("max(x, y, z)", 1, 5, 2), 5);
  EXPECT_EQ(val("sign(x)", -3), -1);
  EXPECT_EQ(val("sign(0)"), 0);
  EXPECT_EQ(val("abs(x)", -3), 3);
  EXPECT_DOUBLE_EQ(val("sin(x)^2 + cos(x)^2", 0.7), 1);
  EXPECT_DOUBLE_EQ(val("tanh(60*x) - tanh(60*(x-y)-30)", 0.3, 0.1),
                   std::tanh(18.0) - std::tanh(60.0 * 0.2 - 30.0));
}

TEST(ExprValues, FewerCoordinatesThanThreeReadAsZero) {
  const Expression e = Expression::parse("x + 10*y + 100*z");
  const double p[3] = {1, 2, 3};
  EXPECT_EQ(e.value(p, 2), 21);
  EXPECT_EQ(e.value(p, 1), 1);
  EXPECT_EQ(e.eval(p, 2).value, 21);
}

TEST(ExprFolding, ConstantSubtreesBecomeOneInstruction) {
  EXPECT_EQ(Expression::parse("sin(pi/2)*3 + 2^3").code_size(), 1u);
  EXPECT_EQ(Expression::parse("2*pi*x").code_size(), 2u);  // (2*pi)*x: load x, multiply by k
  EXPECT_EQ(Expression::parse("x*(2*pi)").code_size(), 2u);
  EXPECT_EQ(Expression::parse("1 ? x : y").code_size(), 1u);
  const Expression e = Expression::parse("x + z");
  EXPECT_TRUE(e.depends_on(0));
  EXPECT_FALSE(e.depends_on(1));
  EXPECT_TRUE(e.depends_on(2));
}

TEST(ExprParameters, SetGetAndCopiesAreIndependent) {
  Expression e = Expression::parse("a*x + b", {"a", "b"});
  const double p[3] = {2, 0, 0};
  EXPECT_EQ(e.value(p), 0);  // parameters start at 0
  e.set("a", 3);
  e.set("b", 1);
  EXPECT_EQ(e.get("a"), 3);
  EXPECT_EQ(e.value(p), 7);
  EXPECT_EQ(e.eval(p).gradient[0], 3);
  Expression c = e;
  c.set("a", 10);
  EXPECT_EQ(c.value(p), 21);
  EXPECT_EQ(e.value(p), 7);
  // A parameter is not folded away even when the rest is constant.
  Expression t = Expression::parse("2*t", {"t"});
  t.set("t", 4);
  EXPECT_EQ(t.value(p), 8);
  EXPECT_EQ(e.parameters().size(), 2u);
  EXPECT_EQ(e.text(), "a*x + b");
}

TEST(ExprDerivatives, PolynomialExactly) {
  const Expression e = Expression::parse("3*x^2*y - 2*x*z^3 + y^4 + 5");
  const double x = 1.3, y = -0.7, z = 2.1;
  const Dual2 d = dual(e, x, y, z);
  expect_dual(d, 3 * x * x * y - 2 * x * z * z * z + y * y * y * y + 5,
              {6 * x * y - 2 * z * z * z, 3 * x * x + 4 * y * y * y, -6 * x * z * z},
              {6 * y, 6 * x, 12 * y * y, -6 * z * z, 0, -12 * x * z}, 1e-14);
}

TEST(ExprDerivatives, TanhLayersOfF2MatchHandDerivedFormulas) {
  const Expression e = Expression::parse("tanh(60*x)-tanh(60*(x-y)-30)");
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.2, 1.2);
  for (int k = 0; k < 200; ++k) {
    const double x = u(rng), y = u(rng);
    const double t1 = std::tanh(60 * x), w = 60 * (x - y) - 30, t2 = std::tanh(w);
    const double s1 = 1 - t1 * t1, s2 = 1 - t2 * t2;  // sech²
    const Dual2 d = dual(e, x, y, 0);
    expect_dual(d, t1 - t2, {60 * s1 - 60 * s2, 60 * s2, 0},
                {-7200 * s1 * t1 + 7200 * s2 * t2, -7200 * s2 * t2, 7200 * s2 * t2, 0, 0, 0}, 1e-12);
  }
}

TEST(ExprDerivatives, ExpSinProductMatchesHandDerivedFormulas) {
  const Expression e = Expression::parse("exp(x*y)*sin(z)");
  const double x = 0.4, y = -1.1, z = 0.8;
  const double E = std::exp(x * y), s = std::sin(z), c = std::cos(z);
  expect_dual(dual(e, x, y, z), E * s, {y * E * s, x * E * s, E * c},
              {y * y * E * s, (1 + x * y) * E * s, x * x * E * s, y * E * c, x * E * c, -E * s}, 1e-12);
}

TEST(ExprDerivatives, QuotientAndPowerRules) {
  // f = x/y: f_x = 1/y, f_y = -x/y², f_xx = 0, f_xy = -1/y², f_yy = 2x/y³
  const double x = 0.9, y = 1.7;
  expect_dual(dual(Expression::parse("x/y"), x, y, 0), x / y, {1 / y, -x / (y * y), 0},
              {0, -1 / (y * y), 2 * x / (y * y * y), 0, 0, 0}, 1e-14);
  // f = x^y: f_x = y x^(y-1), f_y = x^y ln x, f_xy = x^(y-1)(1 + y ln x)
  const double f = std::pow(x, y), l = std::log(x);
  expect_dual(dual(Expression::parse("x^y"), x, y, 0), f, {y * f / x, f * l, 0},
              {y * (y - 1) * f / (x * x), f / x * (1 + y * l), f * l * l, 0, 0, 0}, 1e-13);
  // Negative base with a constant integer exponent keeps finite derivatives.
  expect_dual(dual(Expression::parse("x^3"), -2, 0, 0), -8, {12, 0, 0}, {-12, 0, 0, 0, 0, 0}, 1e-15);
  Expression p = Expression::parse("x^n", {"n"});
  p.set("n", 3);
  expect_dual(dual(p, -2, 0, 0), -8, {12, 0, 0}, {-12, 0, 0, 0, 0, 0}, 1e-15);
  // 2^x: derivatives ln2^k 2^x
  const double l2 = std::log(2.0);
  expect_dual(dual(Expression::parse("2^x"), 1.5, 0, 0), std::pow(2, 1.5), {l2 * std::pow(2, 1.5), 0, 0},
              {l2 * l2 * std::pow(2, 1.5), 0, 0, 0, 0, 0}, 1e-14);
}

TEST(ExprDerivatives, IdentitiesHaveTheirDerivatives) {
  // sin² + cos² = 1, exp(log x) = x, sqrt(x)^2 = x, atan2(y, x) = atan(y/x) for x > 0
  expect_dual(dual(Expression::parse("sin(x*y)^2 + cos(x*y)^2"), 0.3, 1.9, 0), 1, {0, 0, 0},
              {0, 0, 0, 0, 0, 0}, 1e-14);
  expect_dual(dual(Expression::parse("exp(log(x))"), 2.5, 0, 0), 2.5, {1, 0, 0}, {0, 0, 0, 0, 0, 0}, 1e-14);
  expect_dual(dual(Expression::parse("sqrt(x)^2"), 2.5, 0, 0), 2.5, {1, 0, 0}, {0, 0, 0, 0, 0, 0}, 1e-14);
  const Dual2 a = dual(Expression::parse("atan2(y, x)"), 1.3, 0.4, 0);
  const Dual2 b = dual(Expression::parse("atan(y/x)"), 1.3, 0.4, 0);
  expect_dual(a, b.value, b.gradient, b.hessian, 1e-14);
  const Dual2 h = dual(Expression::parse("hypot(x, y)"), 1.3, 0.4, 0);
  const Dual2 s = dual(Expression::parse("sqrt(x^2 + y^2)"), 1.3, 0.4, 0);
  expect_dual(h, s.value, s.gradient, s.hessian, 1e-14);
  const Dual2 t = dual(Expression::parse("tan(x)"), 0.6, 0, 0);
  const Dual2 q = dual(Expression::parse("sin(x)/cos(x)"), 0.6, 0, 0);
  expect_dual(t, q.value, q.gradient, q.hessian, 1e-14);
}

/// Central differences of the value (h = 1e-4 → error ~ h² f''' ~ 1e-8) as an independent check of
/// every function's chain rule, composed with a non-trivial inner function of x, y, z.
TEST(ExprDerivatives, EveryFunctionAgreesWithFiniteDifferences) {
  const std::vector<std::string> fns = {"sin(U)",          "cos(U)",        "tan(U)",
                                        "asin(U)",         "acos(U)",       "atan(U)",
                                        "sinh(U)",         "cosh(U)",       "tanh(U)",
                                        "exp(U)",          "log(U)",        "log10(U)",
                                        "sqrt(U)",         "abs(U - 1)",    "U^2.5",
                                        "2.5^U",           "U^U",           "1/U",
                                        "3 - U",           "U/3",           "atan2(U, x + 2)",
                                        "atan2(x + 2, U)", "hypot(U, y)",   "min(U, 0.9)",
                                        "max(U, 0.9)",     "pow(U, z + 1)", "-U^3"};
  const double p0[3] = {0.3, 0.5, 0.2};
  const double h = 1e-4;
  for (std::string f : fns) {
    for (std::size_t at; (at = f.find('U')) != std::string::npos;)
      f.replace(at, 1, "(0.4 + 0.2*x + 0.3*y*z - 0.1*x^2)");
    const Expression e = Expression::parse(f);
    const Dual2 d = e.eval(p0);
    auto at = [&](int i, double di, int j, double dj) {
      double p[3] = {p0[0], p0[1], p0[2]};
      p[i] += di;
      p[j] += dj;
      return e.value(p);
    };
    for (int i = 0; i < 3; ++i) {
      const double g = (at(i, h, i, 0) - at(i, -h, i, 0)) / (2 * h);
      EXPECT_NEAR(d.gradient[i], g, 1e-7 * std::max(1.0, std::fabs(g))) << f << " d/dx" << i;
    }
    for (int s = 0; s < 6; ++s) {
      static const int row[6] = {0, 1, 1, 2, 2, 2}, col[6] = {0, 0, 1, 0, 1, 2};
      const int i = row[s], j = col[s];
      const double hh = (at(i, h, j, h) - at(i, h, j, -h) - at(i, -h, j, h) + at(i, -h, j, -h)) / (4 * h * h);
      EXPECT_NEAR(d.hessian[s], hh, 1e-5 * std::max(1.0, std::fabs(hh))) << f << " hessian slot " << s;
    }
  }
}

TEST(ExprDerivatives, ConditionalsTakeTheSelectedBranch) {
  const Expression e = Expression::parse("x > 0 ? x^2 : -x");
  EXPECT_EQ(dual(e, 1.5, 0, 0).gradient[0], 3);
  EXPECT_EQ(dual(e, 1.5, 0, 0).hessian[0], 2);
  EXPECT_EQ(dual(e, -1.5, 0, 0).gradient[0], -1);
  EXPECT_EQ(dual(e, -1.5, 0, 0).hessian[0], 0);
  const Dual2 m = dual(Expression::parse("max(x, y^2)"), 0.5, 1.0, 0);
  EXPECT_EQ(m.gradient[0], 0);
  EXPECT_EQ(m.gradient[1], 2);
  const Dual2 c = dual(Expression::parse("(x < y) + 3*x"), 0.5, 1.0, 0);
  EXPECT_EQ(c.value, 2.5);
  EXPECT_EQ(c.gradient[0], 3);
}

TEST(ExprDerivatives, ValueOfEvalEqualsValueBitForBit) {
  const Expression e = Expression::parse("tanh(60*x)-tanh(60*(x-y)-30) + x^2.5/3 - 2^y + atan2(y, x+1)");
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  for (int k = 0; k < 1000; ++k) {
    const double p[3] = {u(rng), u(rng), u(rng)};
    EXPECT_EQ(e.eval(p).value, e.value(p));
  }
}

TEST(ExprDerivatives, ValueOfEvalEqualsValueBitForBitWhenZIsRead) {
  // Reads z, so eval() runs the 3-coordinate forward mode (10 doubles per stack entry).
  const Expression e = Expression::parse("tanh(60*x)-tanh(60*(x-y)-30) + sin(x*y*z)");
  ASSERT_TRUE(e.depends_on(2));
  for (int i = 0; i < 20000; ++i) {
    const double p[3] = {(i % 997) / 997.0, (i % 991) / 991.0, (i % 983) / 983.0};
    ASSERT_EQ(e.eval(p).value, e.value(p)) << i;
  }
}

TEST(ExprValues, F2AgreesWithCompiledCxxAtManyPoints) {
  // The expression of bench/expr_bench.cpp against the same formula compiled by C++: the bytecode
  // does the same operations (60*(x-y)-30 is not refolded), so it agrees to round-off.
  const Expression e = Expression::parse("tanh(60*x)-tanh(60*(x-y)-30)");
  double sum = 0, sum_native = 0;
  for (int i = 0; i < 200000; ++i) {
    const double p[2] = {(i % 997) / 997.0, (i % 991) / 991.0};
    const double native = std::tanh(60 * p[0]) - std::tanh(60 * (p[0] - p[1]) - 30);
    const double v = e.value(p, 2);
    ASSERT_NEAR(v, native, 4e-16) << p[0] << " " << p[1];
    sum += v;
    sum_native += native;
  }
  EXPECT_DOUBLE_EQ(sum, sum_native);
}

TEST(ExprThreads, ConcurrentEvaluationsOfOneExpressionAgree) {
  const Expression e = Expression::parse("tanh(60*x)-tanh(60*(x-y)-30) + x^2*z");
  const int n = 20000, nt = 4;
  std::vector<double> results(static_cast<std::size_t>(n) * nt);
  std::vector<std::thread> threads;
  for (int t = 0; t < nt; ++t)
    threads.emplace_back([&, t] {
      for (int i = 0; i < n; ++i) {
        const double p[3] = {i / double(n), 0.3, 0.7};
        const Dual2 d = e.eval(p);
        results[static_cast<std::size_t>(t) * n + i] = d.value + d.gradient[0] + d.hessian[3];
      }
    });
  for (auto& th : threads) th.join();
  for (int i = 0; i < n; ++i) {
    const double p[3] = {i / double(n), 0.3, 0.7};
    const Dual2 d = e.eval(p);
    for (int t = 0; t < nt; ++t)
      ASSERT_EQ(results[static_cast<std::size_t>(t) * n + i], d.value + d.gradient[0] + d.hessian[3]);
  }
}

TEST(ExprValues, DefaultConstructedExpressionIsZero) {
  const Expression e;
  const double p[3] = {1, 2, 3};
  EXPECT_EQ(e.value(p), 0);
  EXPECT_EQ(e.eval(p).value, 0);
  EXPECT_EQ(e.eval(p).gradient[0], 0);
}

}  // namespace
}  // namespace aniso
