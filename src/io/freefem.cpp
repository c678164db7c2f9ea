#include "io/freefem.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "io/medit_detail.hpp"
#include "io/reader.hpp"

namespace aniso {

bool is_freefem_msh(const std::string& path) {
  const io_detail::FileData data(path);
  io_detail::Reader r(path, data);
  const std::string_view w = r.peek_word();
  return !w.empty() && (std::isdigit(static_cast<unsigned char>(w[0])) != 0);
}

Mesh read_freefem_msh(const std::string& path) {
  const io_detail::FileData data(path);
  io_detail::Reader r(path, data);
  const long long nv = r.integer("number of vertices"), nt = r.integer("number of triangles"),
                  nbe = r.integer("number of boundary edges");
  // each record takes at least 6 bytes ("x y l\n"): a count beyond that is a broken header
  if (nv < 3 || nt < 1 || nbe < 0 || 6 * (nv + nt + nbe) > static_cast<long long>(r.remaining()) + 6)
    r.fail("bad header: expected \"nv nt nbe\" (a FreeFEM .msh) with counts the file can hold");
  Mesh m;
  m.dim = 2;
  for (long long v = 0; v < nv; ++v) {
    double p[2];
    p[0] = r.real("vertex x");
    p[1] = r.real("vertex y");
    if (!std::isfinite(p[0]) || !std::isfinite(p[1])) r.fail("vertex " + std::to_string(v + 1) + ": coordinate not finite");
    m.add_vertex(p, static_cast<int>(r.integer("vertex label")));
  }
  auto index = [&](const char* what) {
    const long long i = r.integer(what);
    if (i < 1 || i > nv) r.fail(std::string(what) + " " + std::to_string(i) + " is not a vertex (1.." + std::to_string(nv) + ")");
    return static_cast<Index>(i - 1);
  };
  for (long long t = 0; t < nt; ++t) {
    const Index a = index("triangle vertex"), b = index("triangle vertex"), c = index("triangle vertex");
    m.add_triangle(a, b, c, static_cast<int>(r.integer("triangle label")));
  }
  for (long long e = 0; e < nbe; ++e) {
    const Index a = index("edge vertex"), b = index("edge vertex");
    m.add_edge(a, b, static_cast<int>(r.integer("edge label")));
  }
  if (!r.at_end()) r.fail("unexpected data after the " + std::to_string(nbe) + " boundary edges");
  io_detail::tag_boundary_vertices(m);
  return m;
}

}  // namespace aniso
