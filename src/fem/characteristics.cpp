#include "fem/characteristics.hpp"

#include "core/error.hpp"

namespace aniso {

namespace {
Expression parse_component(const std::string& text, const std::string& who) {
  try {
    return Expression::parse(text, {"t"});
  } catch (const InputError& e) {
    throw InputError(who + ": " + e.what());
  }
}
}  // namespace

VelocityField::VelocityField(const std::string& vx, const std::string& vy, const std::string& who)
    : component_{parse_component(vx, who + "[0]"), parse_component(vy, who + "[1]")} {}

std::array<double, 2> VelocityField::at(const double* p, double t) const {
  component_[0].set("t", t);
  component_[1].set("t", t);
  return {component_[0].value(p, 2), component_[1].value(p, 2)};
}

std::array<double, 2> VelocityField::foot(const double* p, double t_end, double dt, int substeps) const {
  std::array<double, 2> x = {p[0], p[1]};
  const double h = -dt / substeps;  // backwards in time
  double s = t_end;
  for (int k = 0; k < substeps; ++k) {
    const auto k1 = at(x.data(), s);
    const double x2[2] = {x[0] + 0.5 * h * k1[0], x[1] + 0.5 * h * k1[1]};
    const auto k2 = at(x2, s + 0.5 * h);
    const double x3[2] = {x[0] + 0.5 * h * k2[0], x[1] + 0.5 * h * k2[1]};
    const auto k3 = at(x3, s + 0.5 * h);
    const double x4[2] = {x[0] + h * k3[0], x[1] + h * k3[1]};
    const auto k4 = at(x4, s + h);
    for (int c = 0; c < 2; ++c) x[c] += h / 6 * (k1[c] + 2 * k2[c] + 2 * k3[c] + k4[c]);
    s += h;
  }
  return x;
}

std::vector<double> characteristics_step(const P1Interpolator& from, const std::vector<double>& phi,
                                         const std::vector<double>& points, const VelocityField& velocity,
                                         double t, double dt, int substeps) {
  if (substeps < 1) throw InputError("", 0, "characteristics_step: substeps must be at least 1");
  std::vector<double> feet(points.size());
  for (size_t i = 0; 2 * i < points.size(); ++i) {
    const auto x = velocity.foot(&points[2 * i], t + dt, dt, substeps);
    feet[2 * i] = x[0];
    feet[2 * i + 1] = x[1];
  }
  return from.interpolate(phi, 1, feet);
}

}  // namespace aniso
