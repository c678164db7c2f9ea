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

VelocityField::VelocityField(const std::vector<std::string>& components, const std::string& who) {
  if (components.size() != 2 && components.size() != 3)
    throw InputError(who + ": expected 2 or 3 components, got " + std::to_string(components.size()));
  for (size_t k = 0; k < components.size(); ++k)
    component_.push_back(parse_component(components[k], who + "[" + std::to_string(k) + "]"));
}

std::array<double, 3> VelocityField::at(const double* p, double t) const {
  std::array<double, 3> v{0, 0, 0};
  for (int k = 0; k < dim(); ++k) {
    component_[k].set("t", t);
    v[k] = component_[k].value(p, dim());
  }
  return v;
}

std::array<double, 3> VelocityField::foot(const double* p, double t_end, double dt, int substeps) const {
  const int d = dim();
  std::array<double, 3> x{0, 0, 0};
  for (int c = 0; c < d; ++c) x[c] = p[c];
  const double h = -dt / substeps;  // backwards in time
  double s = t_end;
  for (int k = 0; k < substeps; ++k) {
    auto shifted = [&](const std::array<double, 3>& slope, double by) {
      std::array<double, 3> y = x;
      for (int c = 0; c < d; ++c) y[c] += by * slope[c];
      return y;
    };
    const auto k1 = at(x.data(), s);
    const auto k2 = at(shifted(k1, 0.5 * h).data(), s + 0.5 * h);
    const auto k3 = at(shifted(k2, 0.5 * h).data(), s + 0.5 * h);
    const auto k4 = at(shifted(k3, h).data(), s + h);
    for (int c = 0; c < d; ++c) x[c] += h / 6 * (k1[c] + 2 * k2[c] + 2 * k3[c] + k4[c]);
    s += h;
  }
  return x;
}

template <class Interpolator>
std::vector<double> characteristics_step(const Interpolator& from, const std::vector<double>& phi,
                                         const std::vector<double>& points, const VelocityField& velocity,
                                         double t, double dt, int substeps) {
  if (substeps < 1) throw InputError("", 0, "characteristics_step: substeps must be at least 1");
  const int d = velocity.dim();
  if (d != from.mesh().dim) throw InputError("", 0, "characteristics_step: the velocity's dimension is not the mesh's");
  std::vector<double> feet(points.size());
  for (size_t i = 0; d * i < points.size(); ++i) {
    const auto x = velocity.foot(&points[d * i], t + dt, dt, substeps);
    for (int c = 0; c < d; ++c) feet[d * i + c] = x[c];
  }
  return from.interpolate(phi, 1, feet);
}

template std::vector<double> characteristics_step(const P1Interpolator&, const std::vector<double>&,
                                                  const std::vector<double>&, const VelocityField&, double, double, int);
template std::vector<double> characteristics_step(const TetInterpolator&, const std::vector<double>&,
                                                  const std::vector<double>&, const VelocityField&, double, double, int);

}  // namespace aniso
