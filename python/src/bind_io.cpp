// aniso.read / aniso.write / aniso.read_fields: every format of src/io, through the same
// functions as the command line (outputs written whole: temporary file, then rename; several
// outputs of one call all or none).
#include <filesystem>

#include "aniso/cli.hpp"
#include "bind.hpp"
#include "convert.hpp"
#include "core/error.hpp"
#include "io/gmsh.hpp"
#include "io/mesh_io.hpp"
#include "io/vtu.hpp"
#include "metric/spd.hpp"

namespace aniso::py {

namespace {

std::string extension(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

/// A field as numpy: scalars (n,), vectors (n, d), tensors (n, sym_size(d)).
pyb::array_t<double> field_array(VertexField&& f) {
  const pyb::ssize_t n = f.size();
  if (f.kind == VertexField::kScalar) return give(std::move(f.values), {n});
  return give(std::move(f.values), {n, static_cast<pyb::ssize_t>(f.ncomp)});
}

pyb::object fields_object(std::vector<VertexField>&& fields) {
  if (fields.size() == 1) return field_array(std::move(fields[0]));
  pyb::list l;
  for (VertexField& f : fields) l.append(field_array(std::move(f)));
  return std::move(l);
}

void forward_warnings(const std::vector<std::string>& warnings) {
  if (warnings.empty()) return;
  pyb::object warn = pyb::module_::import("warnings").attr("warn");
  pyb::object category = pyb::module_::import("aniso._aniso").attr("AnisoWarning");
  for (const std::string& w : warnings) warn(w, category, 2);
}

pyb::object read(const std::string& path, pyb::object mesh) {
  std::vector<std::string> warnings;
  const std::string ext = extension(path);
  if (ext == ".sol" || ext == ".solb") {
    std::vector<VertexField> fields;
    if (!mesh.is_none()) {
      fields = read_fields(path, mesh.cast<const Mesh&>(), &warnings);
    } else {
      // no mesh to check against: any vertex count, and the file's own Dimension
      try {
        fields = read_medit_sol(path, 2, -1, &warnings);
      } catch (const InputError& e) {
        if (std::string(e.what()).find("does not match the mesh dimension") == std::string::npos) throw;
        warnings.clear();
        fields = read_medit_sol(path, 3, -1, &warnings);
      }
    }
    forward_warnings(warnings);
    return fields_object(std::move(fields));
  }
  if (!mesh.is_none()) throw InputError(path, 0, "a mesh file: read(path) takes no mesh (read_fields reads a .msh's $NodeData)");
  Mesh m = read_mesh(path, &warnings);
  forward_warnings(warnings);
  return pyb::cast(std::move(m));
}

pyb::list read_fields_of(const std::string& path, const Mesh& mesh) {
  std::vector<std::string> warnings;
  std::vector<VertexField> fields = read_fields(path, mesh, &warnings);
  forward_warnings(warnings);
  pyb::list l;
  for (VertexField& f : fields) l.append(field_array(std::move(f)));
  return l;
}

/// A vertex field from an array, by its columns: 1-D scalars, d vectors, sym_size(d) tensors.
VertexField vertex_field(pyb::handle obj, const std::string& name, const Mesh& mesh) {
  const int d = mesh.dim;
  VertexField f;
  const pyb::array a = pyb::array::ensure(obj);
  if (a && a.ndim() == 1) {
    f.values = vertex_values(obj, name, mesh);
    return f;
  }
  int cols = 0;
  f.values = finite_rows(obj, name, mesh.n_vertices(), {d, sym_size(d)}, &cols);
  f.kind = cols == d ? VertexField::kVector : VertexField::kTensor;
  f.ncomp = cols;
  return f;
}

void write(const std::string& path, pyb::handle data, pyb::object mesh, pyb::object metric, pyb::object fields) {
  const std::string ext = extension(path);
  if (ext == ".sol" || ext == ".solb") {
    if (mesh.is_none()) throw InputError(path, 0, "write(path, values, mesh=...): a .sol needs the mesh of its values");
    const Mesh& m = mesh.cast<const Mesh&>();
    std::vector<VertexField> out;
    if (pyb::isinstance<pyb::list>(data) || pyb::isinstance<pyb::tuple>(data)) {
      int k = 0;
      for (auto item : data) out.push_back(vertex_field(item, "values[" + std::to_string(k++) + "]", m));
    } else {
      out.push_back(vertex_field(data, "values", m));
    }
    check_output_path(path, {".sol", ".solb"});
    OutputBatch batch;
    write_medit_sol(batch.add(path), m.dim, out);
    batch.commit();
    return;
  }
  if (!pyb::isinstance<Mesh>(data)) throw InputError(path, 0, "write(path, mesh): expected an aniso.Mesh");
  const Mesh& m = data.cast<const Mesh&>();
  check_output_path(path, {".mesh", ".meshb", ".msh", ".vtu"});
  const int d = m.dim;
  std::vector<double> tensors;
  if (!metric.is_none()) tensors = metric_rows(metric, "metric", m, d);
  std::vector<NamedArray> point_data;
  if (!fields.is_none()) {
    if (ext != ".vtu") throw InputError("fields", 0, "named fields go to a .vtu (a .mesh's fields: write a .sol)");
    for (auto item : fields.cast<pyb::dict>()) {
      const std::string name = item.first.cast<std::string>();
      point_data.push_back(vtu_point_array(name, vertex_field(item.second, "fields['" + name + "']", m), d));
    }
  }
  OutputBatch batch;
  if (ext == ".vtu") {
    if (!tensors.empty()) point_data.push_back(tensor_array("metric", tensors, d));
    write_vtu(batch.add(path), m, point_data, {});
  } else if (!tensors.empty()) {
    // the metric inside a .msh, else in the .sol beside the mesh (as `aniso adapt -o` writes)
    write_mesh_with_metric(batch.add(path), m, tensors);
    const std::string sol = cli::sibling_sol_path(path);
    if (!sol.empty()) write_medit_sol(batch.add(sol), d, {metric_field(tensors, d)});
  } else {
    write_mesh(batch.add(path), m);
  }
  batch.commit();
}

}  // namespace

void bind_io(pyb::module_& m) {
  m.def("read", &read, pyb::arg("path"), pyb::arg("mesh") = pyb::none(),
        "read(path) -> Mesh for .mesh, .meshb, .msh (Gmsh 2.2/4.1, FreeFEM), .stl; for .sol/.solb its field as an "
        "array (scalars (n,), vectors (n, d), tensors (n, 3|6)), a list when it holds several; with mesh=, the "
        "counts are checked against it");
  m.def("read_fields", &read_fields_of, pyb::arg("path"), pyb::arg("mesh"),
        "the vertex fields of a .sol/.solb or of a .msh's $NodeData for this mesh, as a list of arrays");
  m.def("write", &write, pyb::arg("path"), pyb::arg("data"), pyb::kw_only(), pyb::arg("mesh") = pyb::none(),
        pyb::arg("metric") = pyb::none(), pyb::arg("fields") = pyb::none(),
        "write(path, mesh, metric=None, fields=None): .mesh, .meshb, .msh, .vtu (the metric inside a .msh or a .vtu, "
        "else in the .sol beside; fields: {name: values} for a .vtu); write(path.sol, values, mesh=mesh): a field "
        "(or a list). Written whole: a temporary file, then renamed.");
}

}  // namespace aniso::py
