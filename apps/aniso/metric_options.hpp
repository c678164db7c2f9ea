#pragma once
/// Command-line options shared by `aniso metric` and `aniso adapt --function`: how a Hessian
/// becomes a metric (target count or error, norm, value or gradient error, BAMG spellings) and
/// where the Hessian comes from. Registered in cmd_metric.cpp, the rest in metric_options.cpp.
#include <limits>
#include <string>

#include <CLI/CLI.hpp>

#include "expr/expr.hpp"
#include "metric/hessian_metric.hpp"
#include "metric/recovery.hpp"
#include "pipeline/function_hessian.hpp"

namespace aniso::cli {

struct HessianCliArgs {
  double target = 0, err = 0, norm = 2;
  std::string error_norm = "l2", recovery = "lsq", hessian;  // hessian "": by dimension (function_hessian_options)
  bool iso = false, no_check = false;
  // Bounds: registered here for `aniso metric`; `aniso adapt` has its own and copies them in.
  double hmin = 0, hmax = std::numeric_limits<double>::infinity(), hgrad = 1.3, ratio = 0;
  double anisomax = std::numeric_limits<double>::infinity();
  CLI::Option *target_opt = nullptr, *err_opt = nullptr, *norm_opt = nullptr, *error_norm_opt = nullptr;
};

/// Registers --target --err --norm --error-norm --iso --recovery --hessian --no-check on `app`, and
/// with `with_bounds` also --hmin --hmax --hgrad --ratio (BAMG: the gradation) --anisomax.
void add_hessian_options(CLI::App* app, HessianCliArgs& a, bool with_bounds);

/// The metric options from the parsed arguments. Throws InputError naming the option: --target
/// or --err ≤ 0, --norm ≤ 0, --error-norm linf with a finite --norm, neither --target nor --err.
HessianMetricOptions hessian_metric_options(const HessianCliArgs& a);
/// The same with the options' presence given (the Python module's keywords; the CLI's
/// overload reads them from the registered options).
HessianMetricOptions hessian_metric_options(const HessianCliArgs& a, bool has_target, bool has_err, bool has_norm);

/// Where the Hessian of a function comes from (--hessian, --recovery, --no-check).
FunctionHessianOptions function_hessian_options(const HessianCliArgs& a, int dim);

/// Parses the expression of a command-line option. A syntax error or unknown name becomes one line,
/// "OPTION: <what> at position P in '<text>'" (the compiler's caret display is dropped).
Expression parse_function_option(const std::string& text, const std::string& option = "--function");

/// --recovery lsq|l2 as recovery options.
RecoveryOptions recovery_options(const HessianCliArgs& a);

}  // namespace aniso::cli
