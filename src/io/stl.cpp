#include "io/stl.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <numeric>
#include <string_view>
#include <vector>

#include "core/error.hpp"
#include "io/reader.hpp"

namespace aniso {

namespace {

using Point = std::array<double, 3>;

/// The corners (three per triangle) merged where their coordinates are equal, as a mesh.
Mesh merge_corners(const std::vector<Point>& corners, const std::vector<int>& refs) {
  std::vector<Index> order(corners.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](Index a, Index b) { return corners[a] < corners[b]; });
  std::vector<Index> id(corners.size());
  Mesh m;
  m.dim = 3;
  for (size_t k = 0; k < order.size(); ++k) {
    if (k == 0 || corners[order[k]] != corners[order[k - 1]]) m.add_vertex(corners[order[k]].data());
    id[order[k]] = m.n_vertices() - 1;
  }
  for (size_t t = 0; t < refs.size(); ++t) m.add_triangle(id[3 * t], id[3 * t + 1], id[3 * t + 2], refs[t]);
  return m;
}

bool is_binary(const io_detail::FileData& data) {
  if (data.size() < 84) return false;
  std::uint32_t n;
  std::memcpy(&n, data.data() + 80, 4);
  return data.size() == 84 + 50 * static_cast<std::uint64_t>(n);
}

Mesh read_binary(const std::string& path, const io_detail::FileData& data) {
  std::uint32_t n;
  std::memcpy(&n, data.data() + 80, 4);
  std::vector<Point> corners;
  corners.reserve(3 * static_cast<size_t>(n));
  const char* p = data.data() + 84;
  for (std::uint32_t t = 0; t < n; ++t, p += 50)
    for (int c = 0; c < 3; ++c) {
      Point x;
      for (int d = 0; d < 3; ++d) {
        float f;
        std::memcpy(&f, p + 12 + 12 * c + 4 * d, 4);
        if (!std::isfinite(f))
          throw InputError(path, 0, "byte " + std::to_string(84 + 50 * static_cast<std::uint64_t>(t)) + ": triangle " +
                                        std::to_string(t + 1) + " has a coordinate that is not finite");
        x[d] = f;
      }
      corners.push_back(x);
    }
  return merge_corners(corners, std::vector<int>(n, 1));
}

Mesh read_ascii(const std::string& path, const io_detail::FileData& data) {
  io_detail::Reader r(path, data);
  std::vector<Point> corners;
  std::vector<int> refs;
  int solid = 0;
  auto expect = [&](std::string_view want) {
    const std::string_view w = r.word();
    if (w != want) r.fail("expected '" + std::string(want) + "', found '" + std::string(w.substr(0, 40)) + "'");
  };
  if (r.peek_word() != "solid") r.fail("not an STL file: it starts neither with 'solid' nor with a binary header whose count matches the size");
  while (!r.at_end()) {
    expect("solid");
    ++solid;
    r.rest_of_line();  // the solid's name
    for (;;) {
      const std::string_view w = r.word();
      if (w == "endsolid") {
        r.rest_of_line();
        break;
      }
      if (w != "facet") r.fail("expected 'facet' or 'endsolid', found '" + std::string(w.substr(0, 40)) + "'");
      expect("normal");
      for (int d = 0; d < 3; ++d) r.real("facet normal");
      expect("outer");
      expect("loop");
      for (int c = 0; c < 3; ++c) {
        expect("vertex");
        Point x;
        for (int d = 0; d < 3; ++d) {
          x[d] = r.real("vertex coordinate");
          if (!std::isfinite(x[d])) r.fail("vertex coordinate is not finite");
        }
        corners.push_back(x);
      }
      expect("endloop");
      expect("endfacet");
      refs.push_back(solid);
    }
  }
  if (refs.empty()) throw InputError(path, 0, "no facet");
  return merge_corners(corners, refs);
}

}  // namespace

Mesh read_stl(const std::string& path) {
  const io_detail::FileData data(path);
  return is_binary(data) ? read_binary(path, data) : read_ascii(path, data);
}

}  // namespace aniso
