// PNG pictures of planar meshes: a small triangle rasterizer and a PNG encoder.
//
// The encoder writes the image rows, each prefixed by filter byte 0 (None), deflated by zlib
// (compress2) into IDAT chunks, with zlib's CRC-32 on every chunk. Mesh pictures are flat areas
// and thin lines, which deflate shrinks well without row filters: `make demo`'s mesh drawn 1000 px
// wide takes 170 kB (3.26 MB with the stored blocks this encoder wrote before), 2000 px 400 kB
// (12.5 MB).
#include <zlib.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <cmath>
#include <new>
#include <string>

#include "core/error.hpp"
#include "io/output.hpp"
#include "io/picture_detail.hpp"

namespace aniso {

namespace {

using io_detail::PictureLayout;

void put_be32(std::vector<unsigned char>& out, std::uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<unsigned char>(v >> s));
}

/// Appends the chunk (length, type, data[0, n), CRC-32 of type and data).
void put_chunk(std::vector<unsigned char>& png, const char type[4], const unsigned char* data, std::size_t n) {
  put_be32(png, static_cast<std::uint32_t>(n));
  const std::size_t start = png.size();
  png.insert(png.end(), type, type + 4);
  png.insert(png.end(), data, data + n);
  const uLong crc = crc32(crc32(0L, Z_NULL, 0), &png[start], static_cast<uInt>(png.size() - start));
  put_be32(png, static_cast<std::uint32_t>(crc));
}

/// The zlib stream (header, deflate, Adler-32) of `raw` at zlib's default level.
std::vector<unsigned char> zlib_compress(const std::vector<unsigned char>& raw) {
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  std::vector<unsigned char> z(size);
  const int rc = compress2(z.data(), &size, raw.data(), static_cast<uLong>(raw.size()), Z_DEFAULT_COMPRESSION);
  if (rc == Z_MEM_ERROR) throw std::bad_alloc();
  ANISO_CHECK(rc == Z_OK, "write_png_image: zlib compress2 failed with code " + std::to_string(rc));
  z.resize(size);
  return z;
}

class Canvas {
 public:
  Canvas(int w, int h) {
    img_.width = w;
    img_.height = h;
    img_.rgb.assign(static_cast<std::size_t>(w) * h * 3, 255);
    clip(0, 0, w, h);
  }
  int width() const { return img_.width; }
  int height() const { return img_.height; }
  /// Drawing is limited to the pixels [x0, x1) × [y0, y1) (clamped to the image) until changed.
  void clip(int x0, int y0, int x1, int y1) {
    cx0_ = std::max(0, x0), cy0_ = std::max(0, y0);
    cx1_ = std::min(img_.width, x1), cy1_ = std::min(img_.height, y1);
  }
  void set(int x, int y, const std::array<std::uint8_t, 3>& c) {
    if (x < cx0_ || y < cy0_ || x >= cx1_ || y >= cy1_) return;
    std::uint8_t* p = &img_.rgb[(static_cast<std::size_t>(y) * img_.width + x) * 3];
    p[0] = c[0];
    p[1] = c[1];
    p[2] = c[2];
  }
  /// Fills the pixels whose centres are inside the triangle (either orientation).
  void triangle(const double* a, const double* b, const double* c,
                const std::array<std::uint8_t, 3>& colour) {
    const double area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    if (area == 0) return;
    const double s = area > 0 ? 1.0 : -1.0;
    // the bounding box in doubles first: a zoomed triangle's corners can lie far outside int range
    const double fx0 = std::max<double>(cx0_, std::floor(std::min({a[0], b[0], c[0]})));
    const double fx1 = std::min<double>(cx1_ - 1, std::ceil(std::max({a[0], b[0], c[0]})));
    const double fy0 = std::max<double>(cy0_, std::floor(std::min({a[1], b[1], c[1]})));
    const double fy1 = std::min<double>(cy1_ - 1, std::ceil(std::max({a[1], b[1], c[1]})));
    if (!(fx0 <= fx1 && fy0 <= fy1)) return;
    const int x0 = static_cast<int>(fx0), x1 = static_cast<int>(fx1), y0 = static_cast<int>(fy0), y1 = static_cast<int>(fy1);
    auto edge = [](const double* p, const double* q, double x, double y) {
      return (q[0] - p[0]) * (y - p[1]) - (q[1] - p[1]) * (x - p[0]);
    };
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const double cx = x + 0.5, cy = y + 0.5;
        if (s * edge(a, b, cx, cy) >= 0 && s * edge(b, c, cx, cy) >= 0 && s * edge(c, a, cx, cy) >= 0)
          set(x, y, colour);
      }
  }
  /// A line of `thickness` 1 or 2 pixels.
  void line(const double* a, const double* b, const std::array<std::uint8_t, 3>& colour,
            int thickness) {
    double pa[2] = {a[0], a[1]}, pb[2] = {b[0], b[1]};
    if (!clip_segment(pa, pb)) return;
    a = pa, b = pb;
    const double dx = b[0] - a[0], dy = b[1] - a[1];
    const int steps = std::max(1, static_cast<int>(std::ceil(std::max(std::fabs(dx), std::fabs(dy)))));
    for (int i = 0; i <= steps; ++i) {
      const int x = static_cast<int>(std::floor(a[0] + dx * i / steps));
      const int y = static_cast<int>(std::floor(a[1] + dy * i / steps));
      for (int ox = 0; ox < thickness; ++ox)
        for (int oy = 0; oy < thickness; ++oy) set(x + ox, y + oy, colour);
    }
  }
  RgbImage take() { return std::move(img_); }

 private:
  /// Cuts ab to the clip rectangle, one pixel wider on each side (Liang–Barsky); false when
  /// nothing is left. A zoom puts far endpoints at huge pixel coordinates: stepping to them
  /// pixel by pixel would take forever.
  bool clip_segment(double* a, double* b) const {
    const double lo[2] = {cx0_ - 1.0, cy0_ - 1.0}, hi[2] = {cx1_ + 1.0, cy1_ + 1.0};
    double t0 = 0, t1 = 1;
    for (int k = 0; k < 2; ++k) {
      const double d = b[k] - a[k];
      for (const double bound : {lo[k], hi[k]}) {
        const bool lower = bound == lo[k];
        if (d == 0) {
          if (lower ? a[k] < bound : a[k] > bound) return false;
          continue;
        }
        const double t = (bound - a[k]) / d;
        if ((d > 0) == lower) t0 = std::max(t0, t);
        else t1 = std::min(t1, t);
      }
    }
    if (t0 > t1) return false;
    const double a0[2] = {a[0], a[1]}, d[2] = {b[0] - a[0], b[1] - a[1]};
    for (int k = 0; k < 2; ++k) {
      a[k] = a0[k] + t0 * d[k];
      b[k] = a0[k] + t1 * d[k];
    }
    return true;
  }

  RgbImage img_;
  int cx0_ = 0, cy0_ = 0, cx1_ = 0, cy1_ = 0;
};

constexpr int kLegendChars = 10;  ///< the caption's characters drawn (the numbers are shorter)

/// A 3 x 5 pixel font (each row 3 bits, left column high), drawn 2x: the colour bar's numbers and
/// caption, upper case. Unknown characters are blank.
std::uint16_t glyph(char c) {
  static const char* const kChars = "0123456789.-+ABCDEFGHIJKLMNOPQRSTUVWXYZ_";
  static const std::uint16_t kRows[] = {
      075557, 026227, 071747, 071717, 055711, 074717, 074757, 071111, 075757, 075717,  // 0-9
      000002, 000700, 002720,                                                          // . - +
      025755, 065656, 034443, 065556, 074647, 074644, 034553, 055755, 072227, 011152,  // A-J
      055655, 044447, 057755, 065555, 025552, 065644, 025563, 065655, 034216, 072222,  // K-T
      055557, 055552, 055775, 055255, 055222, 071247, 000007};                         // U-Z _
  const char u = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  for (int i = 0; kChars[i]; ++i)
    if (kChars[i] == u) return kRows[i];
  return 0;
}

/// `text` at (x, y) (its top left), black, glyphs 6 x 10 pixels on an 8-pixel advance.
void draw_text(Canvas& canvas, int x, int y, const std::string& text) {
  for (char c : text) {
    const std::uint16_t g = glyph(c);
    for (int row = 0; row < 5; ++row)
      for (int col = 0; col < 3; ++col)
        if ((g >> (3 * (4 - row) + (2 - col))) & 1)
          for (int dy = 0; dy < 2; ++dy)
            for (int dx = 0; dx < 2; ++dx) canvas.set(x + 2 * col + dx, y + 2 * row + dy, {0, 0, 0});
    x += 8;
  }
}

std::string short_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

void draw_legend(Canvas& canvas, const PictureLayout& L, const PictureOptions& options) {
  const int x0 = static_cast<int>(L.left) + L.width + 15;
  const int h = static_cast<int>(std::min(300.0, std::max(120.0, 0.6 * L.height)));
  const int y0 = static_cast<int>(L.top);
  for (int y = 0; y < h; ++y) {
    const auto c = colormap(1.0 - static_cast<double>(y) / (h - 1));
    for (int x = 0; x < 16; ++x) canvas.set(x0 + x, y0 + y, c);
  }
  const std::array<std::uint8_t, 3> black{0, 0, 0};
  const double corners[4][2] = {{x0 - 1.0, y0 - 1.0}, {x0 + 16.0, y0 - 1.0},
                                {x0 + 16.0, y0 + h * 1.0}, {x0 - 1.0, y0 + h * 1.0}};
  for (int k = 0; k < 4; ++k) canvas.line(corners[k], corners[(k + 1) % 4], black, 1);
  // the bar's ends and its caption, right of it (as the SVG's legend)
  draw_text(canvas, x0 + 22, y0, short_number(options.value_max));
  draw_text(canvas, x0 + 22, y0 + h - 10, short_number(options.value_min));
  draw_text(canvas, x0 + 22, y0 + h / 2 - 5, options.legend_label.substr(0, kLegendChars));
}

}  // namespace

RgbImage render_mesh_image(const Mesh& mesh, const std::vector<double>& cell_value,
                           const PictureOptions& options) {
  io_detail::check_picture_input("", mesh, cell_value, options);
  const int margin = 10;
  const PictureLayout L = io_detail::picture_layout(mesh, options, margin, margin);
  const int legend_w = cell_value.empty() ? 0 : 40 + 8 * kLegendChars;
  Canvas canvas(L.width + 2 * margin + legend_w, L.height + 2 * margin);
  auto pixel = [&](Index v, double* p) {
    p[0] = L.px(mesh.point(v)[0]);
    p[1] = L.py(mesh.point(v)[1]);
  };
  // the mesh is clipped to its area (a window cuts triangles at its sides)
  canvas.clip(margin, margin, margin + L.width, margin + L.height);
  for (Index t = 0; t < mesh.n_triangles(); ++t) {
    if (!io_detail::triangle_in_view(mesh, t, L)) continue;
    double p[3][2];
    for (int j = 0; j < 3; ++j) pixel(mesh.triangles[3 * t + j], p[j]);
    canvas.triangle(p[0], p[1], p[2], io_detail::cell_colour(cell_value, t, options));
  }
  if (io_detail::edges_visible(mesh, L, options))
    for (Index t = 0; t < mesh.n_triangles(); ++t) {
      if (!io_detail::triangle_in_view(mesh, t, L)) continue;
      for (int j = 0; j < 3; ++j) {
        double a[2], b[2];
        pixel(mesh.triangles[3 * t + j], a);
        pixel(mesh.triangles[3 * t + (j + 1) % 3], b);
        canvas.line(a, b, {60, 60, 60}, 1);
      }
    }
  for (Index e = 0; e < mesh.n_edges(); ++e) {
    double a[2], b[2];
    pixel(mesh.edges[2 * e], a);
    pixel(mesh.edges[2 * e + 1], b);
    canvas.line(a, b, {0, 0, 0}, 2);
  }
  canvas.clip(0, 0, canvas.width(), canvas.height());
  if (!cell_value.empty()) draw_legend(canvas, L, options);
  return canvas.take();
}

void write_png_image(const std::string& path, const RgbImage& image) {
  ANISO_CHECK(image.width > 0 && image.height > 0 &&
                  image.rgb.size() == static_cast<std::size_t>(image.width) * image.height * 3,
              "write_png_image: bad image size");
  std::vector<unsigned char> raw;
  raw.reserve((static_cast<std::size_t>(image.width) * 3 + 1) * image.height);
  for (int y = 0; y < image.height; ++y) {
    raw.push_back(0);  // filter type None
    const auto row = image.rgb.begin() + static_cast<std::ptrdiff_t>(y) * image.width * 3;
    raw.insert(raw.end(), row, row + image.width * 3);
  }
  std::vector<unsigned char> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  std::vector<unsigned char> ihdr;
  put_be32(ihdr, static_cast<std::uint32_t>(image.width));
  put_be32(ihdr, static_cast<std::uint32_t>(image.height));
  ihdr.insert(ihdr.end(), {8, 2, 0, 0, 0});  // 8 bits, RGB, deflate, no filter set, no interlace
  put_chunk(png, "IHDR", ihdr.data(), ihdr.size());
  // A chunk holds at most 2^31 - 1 bytes: a larger stream is cut into consecutive IDAT chunks,
  // which a decoder concatenates.
  const std::vector<unsigned char> z = zlib_compress(raw);
  constexpr std::size_t kMaxChunk = std::size_t(1) << 30;
  for (std::size_t at = 0; at < z.size(); at += kMaxChunk)
    put_chunk(png, "IDAT", z.data() + at, std::min(kMaxChunk, z.size() - at));
  put_chunk(png, "IEND", nullptr, 0);
  io_detail::OutputFile out(path);
  out.put_bytes(png.data(), png.size());
  out.commit();
}

void write_png(const std::string& path, const Mesh& mesh, const std::vector<double>& cell_value,
               const PictureOptions& options) {
  io_detail::check_picture_input(path, mesh, cell_value, options);
  write_png_image(path, render_mesh_image(mesh, cell_value, options));
}

}  // namespace aniso
