// The Hessian metric's options from their command-line (or Python keyword) values, shared by
// `aniso metric`, `aniso adapt --function` and the Python module.
#include <cmath>
#include <cstdio>
#include <limits>

#include "cli.hpp"
#include "core/error.hpp"
#include "metric_options.hpp"

namespace aniso::cli {

Expression parse_function_option(const std::string& text, const std::string& option) {
  try {
    return Expression::parse(text);
  } catch (const InputError& e) {
    const std::string what = e.what();
    throw InputError(option, 0, what.substr(0, what.find('\n')));
  }
}

RecoveryOptions recovery_options(const HessianCliArgs& a) {
  RecoveryOptions r;
  r.method = a.recovery == "l2" ? RecoveryMethod::kDoubleL2 : RecoveryMethod::kLeastSquares;
  return r;
}

FunctionHessianOptions function_hessian_options(const HessianCliArgs& a, int dim) {
  FunctionHessianOptions o;
  // Unless asked: recovered in 2D, exact on tetrahedra. Recovery from the vertex values of a 10³
  // Kuhn cube blurs the talk's layers f = tanh(10(sin 2πx cos 2πy + …)): the a priori loop at
  // 44k tetrahedra reached L2 0.135 from recovered Hessians and 0.058 from exact ones (measured,
  // vertex Hessians and metric-space gradation 1.5 both ways).
  const std::string source = !a.hessian.empty() ? a.hessian : dim == 3 ? "exact" : "recovered";
  o.source = source == "exact" ? HessianSource::kExact : HessianSource::kRecovered;
  o.recovery = recovery_options(a);
  o.check_elements = !a.no_check;
  o.envelope = dim == 3;  // only used by the exact source (see function_hessian.hpp)
  return o;
}

HessianMetricOptions hessian_metric_options(const HessianCliArgs& a, bool has_target, bool has_err, bool has_norm) {
  HessianMetricOptions o;
  if (has_target && !(a.target > 0)) throw InputError("--target", 0, "the element count must be > 0 (got " + number(a.target) + ")");
  if (has_err && !(a.err > 0)) throw InputError("--err", 0, "the error must be > 0 (got " + number(a.err) + ")");
  if (!has_target && !has_err) throw InputError("--target", 0, "give an element count (--target N) or an error (--err ε)");
  if (has_norm && !(a.norm > 0)) throw InputError("--norm", 0, "the norm exponent p must be > 0 (got " + number(a.norm) + ")");
  o.quantity = a.error_norm == "h1" ? ErrorQuantity::kGradient : ErrorQuantity::kValue;
  o.norm = a.norm;
  if (a.error_norm == "linf" || (has_err && !has_norm)) {
    if (has_norm && std::isfinite(a.norm))
      throw InputError("--norm", 0, "--error-norm linf is the max norm; it takes no finite --norm");
    o.norm = std::numeric_limits<double>::infinity();
  }
  o.target_elements = has_target ? a.target : 0.0;
  o.error = has_err ? a.err : 0.0;
  o.isotropic = a.iso;
  o.clip.hmin = a.hmin;
  o.clip.hmax = a.hmax;
  o.clip.max_aspect = a.anisomax;
  o.hgrad = a.ratio != 0 ? a.ratio : a.hgrad;
  check_hessian_metric_options(o);
  return o;
}

}  // namespace aniso::cli
