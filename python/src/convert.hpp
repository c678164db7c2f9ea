#pragma once
/// Between numpy arrays and the library's flat vectors, with every check a bad array needs: its
/// shape, its numbers finite, its indices in range. Refusals are InputError naming the argument
/// and the entry (points[3, 1], cells[7, 2]); the module maps InputError to aniso.InputError, a
/// ValueError.
///
/// Out of the library the arrays are not copied: a vector moves into a capsule that the numpy
/// array owns (`give`), or the array is a view of a Mesh's storage that keeps the Mesh alive
/// (`view`). Into the library one copy is made (the library owns its vectors).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "core/types.hpp"
#include "mesh/mesh.hpp"

namespace aniso::py {

namespace pyb = pybind11;

/// The vector, moved into a numpy array of `shape` (its owner from now on).
template <class T>
pyb::array_t<T> give(std::vector<T>&& v, std::vector<pyb::ssize_t> shape) {
  auto* owned = new std::vector<T>(std::move(v));
  pyb::capsule free_it(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return pyb::array_t<T>(shape, owned->data(), free_it);
}

/// The same as a 1-D array.
template <class T>
pyb::array_t<T> give1(std::vector<T>&& v) {
  const pyb::ssize_t n = static_cast<pyb::ssize_t>(v.size());
  return give(std::move(v), {n});
}

/// A numpy view of `v` (rows of `cols`, or 1-D when cols is 0) that keeps `owner` alive.
template <class T>
pyb::array_t<T> view(std::vector<T>& v, pyb::ssize_t cols, pyb::handle owner) {
  const pyb::ssize_t n = cols > 0 ? static_cast<pyb::ssize_t>(v.size()) / cols : static_cast<pyb::ssize_t>(v.size());
  std::vector<pyb::ssize_t> shape = cols > 0 ? std::vector<pyb::ssize_t>{n, cols} : std::vector<pyb::ssize_t>{n};
  if (v.empty()) return pyb::array_t<T>(shape);  // no storage to point at
  return pyb::array_t<T>(shape, v.data(), owner);
}

/// A float array of `rows` x one of `cols` (rows -1: any), every entry finite, row by row.
/// Returns the column count found through `found_cols`.
std::vector<double> finite_rows(pyb::handle obj, const std::string& name, long rows, const std::vector<int>& cols,
                                int* found_cols);
/// An integer array of `rows` (-1: any) x `cols` (0: 1-D), every entry in [0, bound) (bound 0:
/// no bound). Floats are refused, not truncated.
std::vector<Index> index_rows(pyb::handle obj, const std::string& name, long rows, int cols, Index bound);
/// An integer 1-D array of `n` refs (None: zeros).
std::vector<int> refs(pyb::handle obj, const std::string& name, long n);
/// A scalar per vertex of `mesh`, finite (a solution, a level set).
std::vector<double> vertex_values(pyb::handle obj, const std::string& name, const Mesh& mesh);

/// A metric for the vertices of `mesh` in the library's layout (sym_size(d) per vertex, Medit
/// order: m11 m12 m22 [m13 m23 m33]), from: a number (one isotropic size), sizes per vertex
/// (n,), packed tensors (n, sym_size(d)) or full matrices (n, d, d), which must be symmetric.
/// SPD-ness is checked by the library (validate_metric_field), which names the vertex.
std::vector<double> metric_rows(pyb::handle obj, const std::string& name, const Mesh& mesh, int d);

/// The packed tensors as an (n, sym_size(d)) array, moved.
pyb::array_t<double> metric_array(std::vector<double>&& m, int d);

/// A JSON value as Python objects (dict, list, float, int, str, bool, None).
pyb::object to_python(const nlohmann::json& j);
/// Python objects (dict, list, numbers, str, bool, None; numpy scalars through float/int) as JSON.
nlohmann::json to_json(pyb::handle obj);

}  // namespace aniso::py
