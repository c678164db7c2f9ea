#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include <zlib.h>

#include "fixtures.hpp"
#include "io/svg.hpp"
#include "io_test_util.hpp"
#include "mesh/generate.hpp"

namespace aniso {
namespace {

using testing::input_error_of;
using testing::read_text;

bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// An independent bit-by-bit CRC-32 (no table) to check the chunks' CRCs against.
std::uint32_t crc32_bitwise(const unsigned char* p, std::size_t n) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < n; ++i) {
    c ^= p[i];
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return ~c;
}

TEST(Checksums, BitwiseReferenceKnownVector) {
  EXPECT_EQ(crc32_bitwise(reinterpret_cast<const unsigned char*>("123456789"), 9), 0xCBF43926u);
}

TEST(Colormap, EndpointsClampAndNan) {
  EXPECT_EQ(colormap(0.0), (std::array<std::uint8_t, 3>{200, 30, 30}));
  EXPECT_EQ(colormap(1.0), (std::array<std::uint8_t, 3>{40, 100, 200}));
  EXPECT_EQ(colormap(-3.0), colormap(0.0));
  EXPECT_EQ(colormap(7.0), colormap(1.0));
  EXPECT_EQ(colormap(std::nan("")), (std::array<std::uint8_t, 3>{150, 150, 150}));
  // Red falls and blue rises from one end to the other.
  EXPECT_GT(colormap(0.1)[0], colormap(0.9)[0]);
  EXPECT_LT(colormap(0.1)[2], colormap(0.9)[2]);
}

std::uint32_t be32(const std::string& s, std::size_t at) {
  return (std::uint32_t(std::uint8_t(s[at])) << 24) | (std::uint32_t(std::uint8_t(s[at + 1])) << 16) |
         (std::uint32_t(std::uint8_t(s[at + 2])) << 8) | std::uint32_t(std::uint8_t(s[at + 3]));
}

/// A decoded PNG: the image, and the size of its zlib stream.
struct DecodedPng {
  RgbImage image;
  std::size_t idat_bytes = 0;
};

/// Decodes an 8-bit RGB PNG with unfiltered rows, checking the signature, every chunk's CRC
/// (bitwise reference), the IHDR fields, and the zlib stream (zlib's uncompress checks its
/// Adler-32).
DecodedPng decode_png(const std::string& s) {
  DecodedPng out;
  RgbImage& img = out.image;
  EXPECT_EQ(s.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  std::string idat, last_type;
  for (std::size_t at = 8; at < s.size();) {
    const std::uint32_t len = be32(s, at);
    const std::string type = s.substr(at + 4, 4);
    const std::string data = s.substr(at + 8, len);
    EXPECT_EQ(be32(s, at + 8 + len),
              crc32_bitwise(reinterpret_cast<const unsigned char*>(s.data() + at + 4), len + 4))
        << type;
    if (type == "IHDR") {
      img.width = static_cast<int>(be32(data, 0));
      img.height = static_cast<int>(be32(data, 4));
      EXPECT_EQ(data.substr(8), std::string("\x08\x02\x00\x00\x00", 5));  // 8 bits RGB, deflate, no interlace
    } else if (type == "IDAT") {
      idat += data;
    }
    last_type = type;
    at += 12 + len;
  }
  EXPECT_EQ(last_type, "IEND");
  out.idat_bytes = idat.size();
  const std::size_t stride = static_cast<std::size_t>(img.width) * 3 + 1;
  std::vector<unsigned char> raw(stride * img.height + 1);  // one spare byte: a longer stream fails
  uLongf raw_size = raw.size();
  EXPECT_EQ(uncompress(raw.data(), &raw_size, reinterpret_cast<const Bytef*>(idat.data()), idat.size()), Z_OK);
  EXPECT_EQ(raw_size, stride * img.height);
  for (int y = 0; y < img.height && raw_size == stride * img.height; ++y) {
    EXPECT_EQ(raw[y * stride], 0);  // filter None
    img.rgb.insert(img.rgb.end(), raw.begin() + y * stride + 1, raw.begin() + (y + 1) * stride);
  }
  return out;
}

TEST(Png, DecodesToTheRenderedRasterWithColoursAtCentroids) {
  const std::string dir = testing::temp_dir("png");
  const Mesh m = square_grid(1, 1);
  const std::vector<double> q = {0.0, 1.0};
  PictureOptions o;
  o.width = 300;
  write_png(dir + "/a.png", m, q, o);
  const DecodedPng png = decode_png(read_text(dir + "/a.png"));
  const RgbImage& img = png.image;
  const RgbImage ref = render_mesh_image(m, q, o);
  EXPECT_EQ(img.width, ref.width);
  EXPECT_EQ(img.height, ref.height);
  EXPECT_EQ(img.rgb, ref.rgb);
  // Compressed: two flat triangles and a few lines deflate to under 2% of the 330 kB of pixels
  // (stored blocks, as the encoder wrote before zlib, took 100%).
  EXPECT_LT(png.idat_bytes, ref.rgb.size() / 50) << png.idat_bytes;
  EXPECT_EQ(img.width, 300 + 20 + 40 + 8 * 10);  // margins, colour bar and its labels
  for (Index t = 0; t < 2; ++t) {
    double cx = 0, cy = 0;
    for (int j = 0; j < 3; ++j) {
      cx += m.point(m.triangles[3 * t + j])[0] / 3;
      cy += m.point(m.triangles[3 * t + j])[1] / 3;
    }
    const int px = static_cast<int>(10 + cx * 300), py = static_cast<int>(10 + (1 - cy) * 300);
    const std::uint8_t* p = &img.rgb[(static_cast<std::size_t>(py) * img.width + px) * 3];
    EXPECT_EQ((std::array<std::uint8_t, 3>{p[0], p[1], p[2]}), colormap(q[t])) << t;
  }
  // A boundary edge (x = 0) is black; the background outside the mesh is white.
  const std::uint8_t* edge = &img.rgb[(static_cast<std::size_t>(160) * img.width + 10) * 3];
  EXPECT_EQ(edge[0] + edge[1] + edge[2], 0);
  EXPECT_EQ(img.rgb[(static_cast<std::size_t>(2) * img.width + 2) * 3], 255);
}

/// Black pixels right of the colour bar (its labels), by band of rows.
int label_pixels(const RgbImage& img, int x_from, int y0, int y1) {
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x_from; x < img.width; ++x) {
      const std::uint8_t* p = &img.rgb[(static_cast<std::size_t>(y) * img.width + x) * 3];
      n += p[0] + p[1] + p[2] == 0;
    }
  return n;
}

TEST(Png, ColourBarIsLabelledWithItsRangeAndCaption) {
  const Mesh m = square_grid(2, 2);
  const std::vector<double> q(m.n_triangles(), 0.5);
  PictureOptions o;
  o.width = 300;
  const RgbImage a = render_mesh_image(m, q, o);
  const int x_labels = 10 + 300 + 15 + 22;  // right of the bar
  const int top = label_pixels(a, x_labels, 10, 20), middle = label_pixels(a, x_labels, 20, 300);
  EXPECT_GT(top, 10);     // "1"
  EXPECT_GT(middle, 50);  // "QUALITY" and "0"
  o.value_max = 2.5;
  o.legend_label = "u";
  const RgbImage b = render_mesh_image(m, q, o);
  EXPECT_GT(label_pixels(b, x_labels, 10, 20), top);         // "2.5" has more ink than "1"
  EXPECT_LT(label_pixels(b, x_labels, 20, 300), middle);     // "U" less than "QUALITY"
  EXPECT_EQ(label_pixels(render_mesh_image(m, {}, PictureOptions{}), 10 + 1000 + 10, 0, 10), 0);  // no values: no bar
}

TEST(Svg, PolygonsColoursTitleLegendAndAspect) {
  const std::string dir = testing::temp_dir("svg");
  const Mesh m = square_grid(4, 2, 0.0, 0.0, 2.0, 1.0);
  std::vector<double> q;
  for (Index t = 0; t < m.n_triangles(); ++t) q.push_back(t / 15.0);
  PictureOptions o;
  o.title = "a <b> & c";
  write_svg(dir + "/a.svg", m, q, o);
  const std::string s = read_text(dir + "/a.svg");
  std::size_t polygons = 0;
  for (std::size_t at = 0; (at = s.find("<polygon", at)) != std::string::npos; ++at) ++polygons;
  EXPECT_EQ(polygons, 16u);
  char hex[8];
  const auto c = colormap(q[5]);
  std::snprintf(hex, sizeof hex, "#%02x%02x%02x", c[0], c[1], c[2]);
  EXPECT_TRUE(has(s, std::string("fill=\"") + hex + "\"")) << hex;
  EXPECT_TRUE(has(s, "a &lt;b&gt; &amp; c"));
  EXPECT_TRUE(has(s, "linearGradient"));
  EXPECT_TRUE(has(s, ">quality</text>"));
  EXPECT_TRUE(has(s, "stroke-width=\"1.6\""));  // boundary edges
  // 1000 px wide mesh area + margins + legend; height follows the 2:1 aspect.
  EXPECT_TRUE(has(s, "width=\"1150.00\" height=\"570.00\"")) << s.substr(0, 200);
  write_svg(dir + "/b.svg", m, {}, {});
  EXPECT_FALSE(has(read_text(dir + "/b.svg"), "linearGradient"));
}

// Centroid of triangle t.
std::array<double, 2> centroid(const Mesh& m, Index t) {
  std::array<double, 2> c{0, 0};
  for (int j = 0; j < 3; ++j)
    for (int k = 0; k < 2; ++k) c[k] += m.point(m.triangles[3 * t + j])[k] / 3;
  return c;
}

TEST(Png, WindowZoomsAndClipsToTheMeshArea) {
  const Mesh m = square_grid(4, 4);
  std::vector<double> q;
  for (Index t = 0; t < m.n_triangles(); ++t) q.push_back(t / 31.0);
  PictureOptions o;
  o.width = 200;
  o.window = {0.25, 0.25, 0.75, 0.75};
  o.draw_edges = false;
  const RgbImage img = render_mesh_image(m, q, o);
  EXPECT_EQ(img.width, 200 + 20 + 40 + 8 * 10);  // margins, colour bar and its labels
  EXPECT_EQ(img.height, 200 + 20);
  int checked = 0;
  for (Index t = 0; t < m.n_triangles(); ++t) {
    const auto c = centroid(m, t);
    if (c[0] < 0.3 || c[0] > 0.7 || c[1] < 0.3 || c[1] > 0.7) continue;
    const int px = static_cast<int>(10 + (c[0] - 0.25) * 400), py = static_cast<int>(10 + (0.75 - c[1]) * 400);
    const std::uint8_t* p = &img.rgb[(static_cast<std::size_t>(py) * img.width + px) * 3];
    EXPECT_EQ((std::array<std::uint8_t, 3>{p[0], p[1], p[2]}), colormap(q[t])) << t;
    ++checked;
  }
  EXPECT_GE(checked, 4);
  // The margins stay white although triangles extend past the window on every side.
  for (const auto& xy : {std::array<int, 2>{5, 100}, {100, 5}, {214, 100}, {100, 214}}) {
    const std::uint8_t* p = &img.rgb[(static_cast<std::size_t>(xy[1]) * img.width + xy[0]) * 3];
    EXPECT_EQ(p[0] + p[1] + p[2], 3 * 255) << xy[0] << "," << xy[1];
  }
}

TEST(Png, ExtremeZoomIsOneColourAndQuick) {
  // A window 1e-7 wide puts every vertex ~1e9 pixels away: the fill and the edges must be
  // clipped before they are walked.
  const Mesh m = square_grid(2, 2);
  std::vector<double> q(m.n_triangles(), 1.0);
  PictureOptions o;
  o.width = 100;
  o.window = {0.3, 0.1, 0.3000001, 0.1000001};
  const RgbImage img = render_mesh_image(m, q, o);
  const std::uint8_t* p = &img.rgb[(static_cast<std::size_t>(50) * img.width + 50) * 3];
  EXPECT_EQ((std::array<std::uint8_t, 3>{p[0], p[1], p[2]}), colormap(1.0));
}

TEST(Svg, WindowDrawsTheTrianglesInViewClipped) {
  const std::string dir = testing::temp_dir("svg-window");
  const Mesh m = square_grid(4, 4);
  PictureOptions o;
  o.window = {0.0, 0.0, 0.25, 0.25};
  write_svg(dir + "/a.svg", m, {}, o);
  const std::string s = read_text(dir + "/a.svg");
  std::size_t polygons = 0;
  for (std::size_t at = 0; (at = s.find("<polygon", at)) != std::string::npos; ++at) ++polygons;
  // the 2 triangles of the cell [0, 0.25]² and the 6 of the three cells whose boxes touch it
  // (bounding boxes are tested, closed), of the 32
  EXPECT_EQ(polygons, 8u);
  EXPECT_TRUE(has(s, "clip-path=\"url(#view)\""));
}

TEST(Picture, VolumeMeshIsRefused) {
  const std::string dir = testing::temp_dir("svg-3d");
  const std::string msg = input_error_of([&] { write_svg(dir + "/a.svg", cube_grid(1, 1, 1), {}); });
  EXPECT_TRUE(has(msg, "planar")) << msg;
}

}  // namespace
}  // namespace aniso
