#include "io/surface_picture.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/error.hpp"
#include "core/vec.hpp"

namespace aniso {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

RgbImage render_surface_image(const Mesh& m, const SurfaceView& view) {
  ANISO_CHECK(m.dim == 3 && m.n_triangles() > 0, "render_surface_image: a surface mesh");
  // the view's frame: right, up, and towards the viewer
  const double az = view.azimuth_deg * kPi / 180, el = view.elevation_deg * kPi / 180;
  const Vec3 toward{{std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)}};
  const Vec3 right{{-std::sin(az), std::cos(az), 0.0}};
  const Vec3 up = cross(toward, right);
  std::vector<Vec3> s(m.n_vertices());  // screen x, y (model units), depth (larger: nearer)
  Vec3 lo{{1e300, 1e300, 1e300}}, hi{{-1e300, -1e300, -1e300}};
  for (Index v = 0; v < m.n_vertices(); ++v) {
    const Vec3 p = Vec3::load(m.point(v));
    s[v] = Vec3{{dot(p, right), dot(p, up), dot(p, toward)}};
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], s[v][k]), hi[k] = std::max(hi[k], s[v][k]);
  }
  const int margin = 10;
  const double span = std::max(hi[0] - lo[0], 1e-300);
  const double scale = (view.width - 2 * margin) / span;
  RgbImage img;
  img.width = view.width;
  img.height = std::max(16, static_cast<int>(std::ceil((hi[1] - lo[1]) * scale)) + 2 * margin);
  img.rgb.assign(3 * static_cast<size_t>(img.width) * img.height, 255);
  std::vector<double> depth(static_cast<size_t>(img.width) * img.height, -std::numeric_limits<double>::infinity());
  auto px = [&](const Vec3& q) { return Vec2{{margin + (q[0] - lo[0]) * scale, margin + (hi[1] - q[1]) * scale}}; };
  const Vec3 light = (1.0 / norm(toward + 0.5 * up)) * (toward + 0.5 * up);
  for (Index t = 0; t < m.n_triangles(); ++t) {
    const Index* c = &m.triangles[3 * static_cast<size_t>(t)];
    const Vec3 a = Vec3::load(m.point(c[0])), b = Vec3::load(m.point(c[1])), d = Vec3::load(m.point(c[2]));
    Vec3 n = cross(b - a, d - a);
    const double nn = norm(n);
    if (!(nn > 0)) continue;
    n = (1.0 / nn) * n;
    // both sides lit alike (an open surface shows its back); a bluish grey
    const double shade = 0.25 + 0.75 * std::fabs(dot(n, light));
    const std::uint8_t col[3] = {static_cast<std::uint8_t>(110 * shade + 40), static_cast<std::uint8_t>(150 * shade + 40),
                                 static_cast<std::uint8_t>(200 * shade + 40)};
    const Vec2 p0 = px(s[c[0]]), p1 = px(s[c[1]]), p2 = px(s[c[2]]);
    const double area = (p1[0] - p0[0]) * (p2[1] - p0[1]) - (p2[0] - p0[0]) * (p1[1] - p0[1]);
    if (area == 0) continue;
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min({p0[0], p1[0], p2[0]})))),
              x1 = std::min(img.width - 1, static_cast<int>(std::ceil(std::max({p0[0], p1[0], p2[0]})))),
              y0 = std::max(0, static_cast<int>(std::floor(std::min({p0[1], p1[1], p2[1]})))),
              y1 = std::min(img.height - 1, static_cast<int>(std::ceil(std::max({p0[1], p1[1], p2[1]}))));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const double qx = x + 0.5, qy = y + 0.5;
        const double w1 = ((qx - p0[0]) * (p2[1] - p0[1]) - (p2[0] - p0[0]) * (qy - p0[1])) / area;
        const double w2 = ((p1[0] - p0[0]) * (qy - p0[1]) - (qx - p0[0]) * (p1[1] - p0[1])) / area;
        const double w0 = 1 - w1 - w2;
        if (w0 < 0 || w1 < 0 || w2 < 0) continue;
        const double z = w0 * s[c[0]][2] + w1 * s[c[1]][2] + w2 * s[c[2]][2];
        double& zb = depth[static_cast<size_t>(y) * img.width + x];
        if (z <= zb) continue;
        zb = z;
        std::copy(col, col + 3, &img.rgb[3 * (static_cast<size_t>(y) * img.width + x)]);
      }
  }
  if (view.edges) {
    // edges over the visible faces: a sample draws when it is not behind what the pixel shows
    const double eps = 3.0 / scale;  // three pixels of depth: an inclined face's own edges stay drawn
    for (Index t = 0; t < m.n_triangles(); ++t)
      for (int k = 0; k < 3; ++k) {
        const Vec3 a = s[m.triangles[3 * t + k]], b = s[m.triangles[3 * t + (k + 1) % 3]];
        const Vec2 pa = px(a), pb = px(b);
        const int steps = std::max(1, static_cast<int>(std::ceil(std::max(std::fabs(pb[0] - pa[0]), std::fabs(pb[1] - pa[1])))));
        for (int i = 0; i <= steps; ++i) {
          const double u = double(i) / steps;
          const int x = static_cast<int>(pa[0] + u * (pb[0] - pa[0])), y = static_cast<int>(pa[1] + u * (pb[1] - pa[1]));
          if (x < 0 || y < 0 || x >= img.width || y >= img.height) continue;
          const double z = a[2] + u * (b[2] - a[2]);
          if (z + eps < depth[static_cast<size_t>(y) * img.width + x]) continue;
          std::uint8_t* p = &img.rgb[3 * (static_cast<size_t>(y) * img.width + x)];
          p[0] = p[1] = p[2] = 40;
        }
      }
  }
  return img;
}

void write_surface_png(const std::string& path, const Mesh& surface, const SurfaceView& view) {
  write_png_image(path, render_surface_image(surface, view));
}

}  // namespace aniso
