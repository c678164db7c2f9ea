#include "convert.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "aniso/cli.hpp"
#include "core/error.hpp"
#include "metric/spd.hpp"

namespace aniso::py {

namespace {

/// The object as a numpy array (lists too), or InputError naming it.
pyb::array as_array(pyb::handle obj, const std::string& name) {
  pyb::array a = pyb::array::ensure(obj);
  if (!a) throw InputError(name, 0, "expected an array of numbers");
  return a;
}

std::string shape_text(const pyb::array& a) {
  std::string s = "(";
  for (pyb::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

std::string cols_text(const std::vector<int>& cols) {
  std::string s;
  for (size_t i = 0; i < cols.size(); ++i) s += (i ? (i + 1 == cols.size() ? " or " : ", ") : "") + std::to_string(cols[i]);
  return s;
}

/// The array's entries as doubles, row-major, after the kind checks (numbers, not booleans).
std::vector<double> doubles(const pyb::array& a, const std::string& name) {
  const char kind = a.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u') throw InputError(name, 0, "expected numbers (got dtype " + std::string(pyb::str(a.dtype())) + ")");
  auto d = pyb::array_t<double, pyb::array::c_style | pyb::array::forcecast>::ensure(a);
  if (!d) throw InputError(name, 0, "expected an array of numbers");
  return std::vector<double>(d.data(), d.data() + d.size());
}

std::string entry(const std::string& name, size_t k, long cols) {
  if (cols <= 0) return name + "[" + std::to_string(k) + "]";
  return name + "[" + std::to_string(k / cols) + ", " + std::to_string(k % cols) + "]";
}

}  // namespace

std::vector<double> finite_rows(pyb::handle obj, const std::string& name, long rows, const std::vector<int>& cols,
                                int* found_cols) {
  const pyb::array a = as_array(obj, name);
  const bool shape_ok = a.ndim() == 2 && (rows < 0 || a.shape(0) == rows) &&
                        std::find(cols.begin(), cols.end(), static_cast<int>(a.shape(1))) != cols.end();
  if (!shape_ok)
    throw InputError(name, 0, "expected shape (" + (rows < 0 ? std::string("n") : std::to_string(rows)) + ", " + cols_text(cols) +
                                  "), got " + shape_text(a));
  std::vector<double> v = doubles(a, name);
  for (size_t k = 0; k < v.size(); ++k)
    if (!std::isfinite(v[k])) throw InputError(name, 0, entry(name, k, a.shape(1)) + " is not finite (" + cli::number(v[k]) + ")");
  if (found_cols) *found_cols = static_cast<int>(a.shape(1));
  return v;
}

std::vector<Index> index_rows(pyb::handle obj, const std::string& name, long rows, int cols, Index bound) {
  const pyb::array a = as_array(obj, name);
  const bool shape_ok = cols > 0 ? a.ndim() == 2 && a.shape(1) == cols : a.ndim() == 1;
  if (!shape_ok || (rows >= 0 && a.shape(0) != rows))
    throw InputError(name, 0, "expected shape (" + (rows < 0 ? std::string("m") : std::to_string(rows)) +
                                  (cols > 0 ? ", " + std::to_string(cols) + ")" : ",)") + ", got " + shape_text(a));
  const char kind = a.dtype().kind();
  if (a.size() > 0 && kind != 'i' && kind != 'u')
    throw InputError(name, 0, "expected integers (got dtype " + std::string(pyb::str(a.dtype())) + ")");
  auto w = pyb::array_t<long long, pyb::array::c_style | pyb::array::forcecast>::ensure(a);
  if (!w) throw InputError(name, 0, "expected an array of integers");
  std::vector<Index> out(static_cast<size_t>(w.size()));
  for (size_t k = 0; k < out.size(); ++k) {
    const long long x = w.data()[k];
    if (x < 0 || (bound > 0 && x >= static_cast<long long>(bound)))
      throw InputError(name, 0, entry(name, k, cols) + " = " + std::to_string(x) + " is out of range [0, " +
                                    std::to_string(static_cast<long long>(bound)) + ")");
    if (x > static_cast<long long>(std::numeric_limits<Index>::max()))
      throw InputError(name, 0, entry(name, k, cols) + " = " + std::to_string(x) + " needs the 64-bit build (-DANISO_INDEX64=ON)");
    out[k] = static_cast<Index>(x);
  }
  return out;
}

std::vector<int> refs(pyb::handle obj, const std::string& name, long n) {
  if (obj.is_none()) return std::vector<int>(static_cast<size_t>(n), 0);
  const pyb::array a = as_array(obj, name);
  if (a.ndim() != 1 || a.shape(0) != n)
    throw InputError(name, 0, "expected shape (" + std::to_string(n) + ",), got " + shape_text(a));
  const char kind = a.dtype().kind();
  if (n > 0 && kind != 'i' && kind != 'u') throw InputError(name, 0, "expected integers (got dtype " + std::string(pyb::str(a.dtype())) + ")");
  auto w = pyb::array_t<long long, pyb::array::c_style | pyb::array::forcecast>::ensure(a);
  std::vector<int> out(static_cast<size_t>(n));
  for (long k = 0; k < n; ++k) {
    const long long x = w.data()[k];
    if (x < -2147483648LL || x > 2147483647LL) throw InputError(name, 0, entry(name, k, 0) + " does not fit a 32-bit ref");
    out[k] = static_cast<int>(x);
  }
  return out;
}

std::vector<double> vertex_values(pyb::handle obj, const std::string& name, const Mesh& mesh) {
  const pyb::array a = as_array(obj, name);
  const bool column = a.ndim() == 2 && a.shape(1) == 1;  // (n, 1), as read() returns no scalar so, but users may
  if (!(a.ndim() == 1 || column) || a.shape(0) != mesh.n_vertices())
    throw InputError(name, 0, "expected one value per vertex, shape (" + std::to_string(mesh.n_vertices()) + ",), got " + shape_text(a));
  std::vector<double> v = doubles(a, name);
  for (size_t k = 0; k < v.size(); ++k)
    if (!std::isfinite(v[k])) throw InputError(name, 0, entry(name, k, 0) + " is not finite (" + cli::number(v[k]) + ")");
  return v;
}

std::vector<double> metric_rows(pyb::handle obj, const std::string& name, const Mesh& mesh, int d) {
  const size_t n = static_cast<size_t>(mesh.n_vertices()), s = static_cast<size_t>(sym_size(d));
  auto isotropic = [&](const std::vector<double>& h) {
    std::vector<double> m(n * s, 0.0);
    for (size_t v = 0; v < n; ++v) {
      if (!(h[v] > 0)) throw InputError(name, 0, entry(name, v, 0) + " = " + cli::number(h[v]) + " is not a size (> 0)");
      for (int i = 0; i < d; ++i) m[v * s + static_cast<size_t>(i * (i + 3) / 2)] = 1.0 / (h[v] * h[v]);
    }
    return m;
  };
  if (pyb::isinstance<pyb::float_>(obj) || pyb::isinstance<pyb::int_>(obj)) {
    const double h = obj.cast<double>();
    if (!(h > 0) || !std::isfinite(h)) throw InputError(name, 0, "the size " + cli::number(h) + " is not positive and finite");
    return isotropic(std::vector<double>(n, h));
  }
  const pyb::array a = as_array(obj, name);
  if (a.ndim() == 1) return isotropic(vertex_values(obj, name, mesh));
  if (a.ndim() == 2) {
    if (a.shape(0) != static_cast<pyb::ssize_t>(n))
      throw InputError(name, 0, "has " + std::to_string(a.shape(0)) + " metrics for " + std::to_string(n) + " vertices");
    return finite_rows(obj, name, static_cast<long>(n), {static_cast<int>(s)}, nullptr);
  }
  if (a.ndim() == 3 && a.shape(0) == static_cast<pyb::ssize_t>(n) && a.shape(1) == d && a.shape(2) == d) {
    const std::vector<double> full = doubles(a, name);
    std::vector<double> m(n * s);
    for (size_t v = 0; v < n; ++v) {
      const double* f = &full[v * d * d];
      for (int i = 0; i < d; ++i)
        for (int j = 0; j <= i; ++j) {
          const double x = f[i * d + j], y = f[j * d + i];
          if (!std::isfinite(x) || !std::isfinite(y))
            throw InputError(name, 0, name + "[" + std::to_string(v) + "] is not finite");
          if (std::fabs(x - y) > 1e-12 * (std::fabs(x) + std::fabs(y)))
            throw InputError(name, 0, name + "[" + std::to_string(v) + "] is not symmetric (" + cli::number(x) + " against " + cli::number(y) + ")");
          m[v * s + static_cast<size_t>(i * (i + 1) / 2 + j)] = 0.5 * (x + y);
        }
    }
    return m;
  }
  throw InputError(name, 0, "expected a size, sizes (n,), tensors (n, " + std::to_string(s) + ") or matrices (n, " +
                                std::to_string(d) + ", " + std::to_string(d) + ") for n = " + std::to_string(n) +
                                " vertices, got " + shape_text(a));
}

pyb::array_t<double> metric_array(std::vector<double>&& m, int d) {
  const pyb::ssize_t s = sym_size(d);
  const pyb::ssize_t n = static_cast<pyb::ssize_t>(m.size()) / s;
  return give(std::move(m), {n, s});
}

pyb::object to_python(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null: return pyb::none();
    case nlohmann::json::value_t::boolean: return pyb::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer: return pyb::int_(j.get<long long>());
    case nlohmann::json::value_t::number_unsigned: return pyb::int_(j.get<unsigned long long>());
    case nlohmann::json::value_t::number_float: return pyb::float_(j.get<double>());
    case nlohmann::json::value_t::string: return pyb::str(j.get<std::string>());
    case nlohmann::json::value_t::array: {
      pyb::list l;
      for (const auto& x : j) l.append(to_python(x));
      return std::move(l);
    }
    case nlohmann::json::value_t::object: {
      pyb::dict d;
      for (auto it = j.begin(); it != j.end(); ++it) d[pyb::str(it.key())] = to_python(it.value());
      return std::move(d);
    }
    default: return pyb::none();
  }
}

nlohmann::json to_json(pyb::handle obj) {
  if (obj.is_none()) return nullptr;
  if (pyb::isinstance<pyb::bool_>(obj)) return obj.cast<bool>();
  if (pyb::isinstance<pyb::int_>(obj)) return obj.cast<long long>();
  if (pyb::isinstance<pyb::float_>(obj)) return obj.cast<double>();
  if (pyb::isinstance<pyb::str>(obj)) return obj.cast<std::string>();
  if (pyb::isinstance<pyb::dict>(obj)) {
    nlohmann::json j = nlohmann::json::object();
    for (auto item : obj.cast<pyb::dict>()) {
      if (!pyb::isinstance<pyb::str>(item.first)) throw InputError("problem", 0, "a key is not a string: " + std::string(pyb::repr(item.first)));
      j[item.first.cast<std::string>()] = to_json(item.second);
    }
    return j;
  }
  if (pyb::isinstance<pyb::list>(obj) || pyb::isinstance<pyb::tuple>(obj) || pyb::isinstance<pyb::array>(obj)) {
    nlohmann::json j = nlohmann::json::array();
    for (auto x : pyb::iter(obj)) j.push_back(to_json(x));
    return j;
  }
  // numpy scalars and other numbers
  if (pyb::hasattr(obj, "__float__")) {
    const pyb::object o = pyb::reinterpret_borrow<pyb::object>(obj);
    if (pyb::hasattr(obj, "__index__")) return pyb::int_(o).cast<long long>();
    return pyb::float_(o).cast<double>();
  }
  throw InputError("problem", 0, "cannot be written as JSON: " + std::string(pyb::repr(obj)));
}

}  // namespace aniso::py
