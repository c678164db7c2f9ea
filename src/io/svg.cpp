// SVG pictures of planar meshes, and the layout / colour map shared with the PNG renderer.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.hpp"
#include "io/output.hpp"
#include "io/picture_detail.hpp"

namespace aniso {

namespace {

struct ColourStop {
  double t;
  std::uint8_t rgb[3];
};
constexpr ColourStop kStops[] = {{0.0, {200, 30, 30}},  {0.35, {240, 140, 30}},
                                 {0.6, {230, 210, 50}}, {0.8, {70, 170, 80}},
                                 {1.0, {40, 100, 200}}};

}  // namespace

std::array<std::uint8_t, 3> colormap(double t) {
  if (!std::isfinite(t)) return {150, 150, 150};
  t = std::clamp(t, 0.0, 1.0);
  std::size_t i = 1;
  while (i + 1 < std::size(kStops) && t > kStops[i].t) ++i;
  const ColourStop& a = kStops[i - 1];
  const ColourStop& b = kStops[i];
  const double s = (t - a.t) / (b.t - a.t);
  std::array<std::uint8_t, 3> c{};
  for (int k = 0; k < 3; ++k)
    c[k] = static_cast<std::uint8_t>(std::lround(a.rgb[k] + s * (b.rgb[k] - a.rgb[k])));
  return c;
}

namespace io_detail {

PictureLayout picture_layout(const Mesh& mesh, const PictureOptions& options, double left, double top) {
  double lo[2] = {0, 0}, hi[2] = {1, 1};
  if (options.has_window()) {
    lo[0] = options.window[0], lo[1] = options.window[1], hi[0] = options.window[2], hi[1] = options.window[3];
  } else if (mesh.n_vertices() > 0) {
    for (int k = 0; k < 2; ++k) lo[k] = hi[k] = mesh.xyz[k];
    for (Index v = 0; v < mesh.n_vertices(); ++v)
      for (int k = 0; k < 2; ++k) {
        lo[k] = std::min(lo[k], mesh.point(v)[k]);
        hi[k] = std::max(hi[k], mesh.point(v)[k]);
      }
  }
  const int width = options.width;
  const double w = std::max(hi[0] - lo[0], 1e-300), h = std::max(hi[1] - lo[1], 0.0);
  PictureLayout L;
  L.xmin = lo[0];
  L.ymax = hi[1];
  L.left = left;
  L.top = top;
  L.scale = width / w;
  if (h * L.scale > 4.0 * width) L.scale = 4.0 * width / h;  // very tall meshes
  L.width = std::max(1, static_cast<int>(std::ceil(w * L.scale)));
  L.height = std::max(1, static_cast<int>(std::ceil(h * L.scale)));
  return L;
}

namespace {
bool box_in_view(double x0, double x1, double y0, double y1, const PictureLayout& L) {
  return x1 >= L.left && x0 <= L.left + L.width && y1 >= L.top && y0 <= L.top + L.height;
}
}  // namespace

bool triangle_in_view(const Mesh& mesh, Index t, const PictureLayout& L) {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (int j = 0; j < 3; ++j) {
    const double* p = mesh.point(mesh.triangles[3 * t + j]);
    x0 = std::min(x0, L.px(p[0])), x1 = std::max(x1, L.px(p[0]));
    y0 = std::min(y0, L.py(p[1])), y1 = std::max(y1, L.py(p[1]));
  }
  return box_in_view(x0, x1, y0, y1, L);
}

bool segment_in_view(const double* a, const double* b, const PictureLayout& L) {
  return box_in_view(std::min(L.px(a[0]), L.px(b[0])), std::max(L.px(a[0]), L.px(b[0])),
                     std::min(L.py(a[1]), L.py(b[1])), std::max(L.py(a[1]), L.py(b[1])), L);
}

void check_picture_input(const std::string& path, const Mesh& mesh,
                         const std::vector<double>& cell_value, const PictureOptions& options) {
  if (mesh.dim != 2 || mesh.n_tetrahedra() > 0)
    throw InputError(path, 0, "a picture needs a planar (2D) triangle mesh");
  ANISO_CHECK(cell_value.empty() || cell_value.size() == static_cast<std::size_t>(mesh.n_triangles()),
              "picture: one value per triangle expected");
  ANISO_CHECK(options.width > 0 && options.width <= 100000, "picture: width out of range");
  const auto& w = options.window;
  ANISO_CHECK(!options.has_window() || (std::isfinite(w[0] + w[1] + w[2] + w[3]) && w[2] > w[0] && w[3] > w[1]),
              "picture: empty window");
}

bool edges_visible(const Mesh& mesh, const PictureLayout& L, const PictureOptions& options) {
  if (!options.draw_edges || mesh.n_triangles() == 0) return false;
  Index in_view = mesh.n_triangles();
  if (options.has_window()) {
    in_view = 0;
    for (Index t = 0; t < mesh.n_triangles(); ++t) in_view += triangle_in_view(mesh, t, L) ? 1 : 0;
    if (in_view == 0) return false;
  }
  const double area_px = static_cast<double>(L.width) * L.height;
  return area_px / in_view >= 16.0;
}

std::array<std::uint8_t, 3> cell_colour(const std::vector<double>& cell_value, Index t,
                                        const PictureOptions& o) {
  if (cell_value.empty()) return {205, 215, 230};
  const double span = o.value_max - o.value_min;
  return colormap(span != 0 ? (cell_value[t] - o.value_min) / span : 0.5);
}

}  // namespace io_detail

namespace {

using io_detail::OutputFile;
using io_detail::PictureLayout;

void put_fixed(OutputFile& out, double v) {
  char buf[32];
  const int n = std::snprintf(buf, sizeof buf, "%.2f", v);
  out.put(std::string_view(buf, static_cast<std::size_t>(n)));
}

void put_text(OutputFile& out, const std::string& s) {
  for (char c : s) {
    if (c == '&') out.put("&amp;");
    else if (c == '<') out.put("&lt;");
    else if (c == '>') out.put("&gt;");
    else out.put(c);
  }
}

void put_colour(OutputFile& out, const std::array<std::uint8_t, 3>& c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c[0], c[1], c[2]);
  out.put(std::string_view(buf, 7));
}

void svg_triangles(OutputFile& out, const Mesh& m, const std::vector<double>& values,
                   const PictureLayout& L, const PictureOptions& o) {
  if (io_detail::edges_visible(m, L, o))
    out.put("<g stroke=\"#303030\" stroke-width=\"0.4\" stroke-linejoin=\"round\">\n");
  else
    out.put("<g stroke=\"none\">\n");
  for (Index t = 0; t < m.n_triangles(); ++t) {
    if (!io_detail::triangle_in_view(m, t, L)) continue;
    out.put("<polygon points=\"");
    for (int j = 0; j < 3; ++j) {
      const double* p = m.point(m.triangles[3 * t + j]);
      if (j) out.put(' ');
      put_fixed(out, L.px(p[0]));
      out.put(',');
      put_fixed(out, L.py(p[1]));
    }
    out.put("\" fill=\"");
    put_colour(out, io_detail::cell_colour(values, t, o));
    out.put("\"/>\n");
  }
  out.put("</g>\n");
}

void svg_boundary(OutputFile& out, const Mesh& m, const PictureLayout& L) {
  if (m.n_edges() == 0) return;
  out.put("<path fill=\"none\" stroke=\"#000000\" stroke-width=\"1.6\" stroke-linecap=\"round\" d=\"");
  for (Index e = 0; e < m.n_edges(); ++e) {
    const double* a = m.point(m.edges[2 * e]);
    const double* b = m.point(m.edges[2 * e + 1]);
    if (!io_detail::segment_in_view(a, b, L)) continue;
    out.put('M');
    put_fixed(out, L.px(a[0]));
    out.put(' ');
    put_fixed(out, L.py(a[1]));
    out.put('L');
    put_fixed(out, L.px(b[0]));
    out.put(' ');
    put_fixed(out, L.py(b[1]));
  }
  out.put("\"/>\n");
}

void svg_legend(OutputFile& out, const PictureLayout& L, const PictureOptions& o) {
  const double x = L.left + L.width + 30, y = L.top, h = std::min(300.0, std::max(120.0, 0.6 * L.height));
  out.put("<defs><linearGradient id=\"cmap\" x1=\"0\" y1=\"1\" x2=\"0\" y2=\"0\">\n");
  for (const double t : {0.0, 0.35, 0.6, 0.8, 1.0}) {
    out.put("<stop offset=\"");
    put_fixed(out, t);
    out.put("\" stop-color=\"");
    put_colour(out, colormap(t));
    out.put("\"/>\n");
  }
  out.put("</linearGradient></defs>\n<rect x=\"");
  put_fixed(out, x);
  out.put("\" y=\"");
  put_fixed(out, y);
  out.put("\" width=\"18\" height=\"");
  put_fixed(out, h);
  out.put("\" fill=\"url(#cmap)\" stroke=\"#000\" stroke-width=\"0.8\"/>\n");
  for (int i = 0; i <= 4; ++i) {
    const double f = i / 4.0;
    char label[32];
    std::snprintf(label, sizeof label, "%.3g", o.value_min + f * (o.value_max - o.value_min));
    out.put("<text x=\"");
    put_fixed(out, x + 24);
    out.put("\" y=\"");
    put_fixed(out, y + h * (1 - f) + 4);
    out.put("\" font-size=\"12\">");
    out.put(label);
    out.put("</text>\n");
  }
  out.put("<text x=\"");
  put_fixed(out, x);
  out.put("\" y=\"");
  put_fixed(out, y + h + 20);
  out.put("\" font-size=\"13\">");
  put_text(out, o.legend_label);
  out.put("</text>\n");
}

}  // namespace

void write_svg(const std::string& path, const Mesh& mesh, const std::vector<double>& cell_value,
               const PictureOptions& options) {
  io_detail::check_picture_input(path, mesh, cell_value, options);
  const double margin = 20, title_h = options.title.empty() ? 0 : 30;
  const PictureLayout L = io_detail::picture_layout(mesh, options, margin, margin + title_h);
  const double legend_w = cell_value.empty() ? 0 : 110;
  OutputFile out(path);
  out.put("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"");
  put_fixed(out, L.width + 2 * margin + legend_w);
  out.put("\" height=\"");
  put_fixed(out, L.height + 2 * margin + title_h);
  out.put("\" font-family=\"sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n");
  if (!options.title.empty()) {
    out.put("<text x=\"20\" y=\"34\" font-size=\"18\">");
    put_text(out, options.title);
    out.put("</text>\n");
  }
  // the mesh is clipped to its area (a window cuts triangles at its sides)
  out.put("<clipPath id=\"view\"><rect x=\"");
  put_fixed(out, L.left);
  out.put("\" y=\"");
  put_fixed(out, L.top);
  out.put("\" width=\"");
  put_fixed(out, L.width);
  out.put("\" height=\"");
  put_fixed(out, L.height);
  out.put("\"/></clipPath>\n<g clip-path=\"url(#view)\">\n");
  svg_triangles(out, mesh, cell_value, L, options);
  svg_boundary(out, mesh, L);
  out.put("</g>\n");
  if (!cell_value.empty()) svg_legend(out, L, options);
  out.put("</svg>\n");
  out.commit();
}

}  // namespace aniso
