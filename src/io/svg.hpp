#pragma once
/// Pictures of planar meshes: SVG (vector, with title and colour-bar legend) and PNG (raster,
/// deflated by zlib, its colour bar labelled with its range and caption in a 3 x 5 pixel font).
///
/// Triangles are filled by a colour map of one value per triangle (e.g. the quality in [0,1]);
/// edges are thin dark lines, boundary edges (the mesh's edge array) thicker black lines.
/// The picture keeps the aspect ratio of the mesh's bounding box (or of the window, when one is
/// set: a zoom on a layer), scaled to a fixed width; what lies outside the window is clipped.
///
/// Colour map, piecewise linear in t = (value - value_min) / (value_max - value_min), clamped:
///   t = 0 red (200,30,30), 0.35 orange (240,140,30), 0.6 yellow (230,210,50),
///   0.8 green (70,170,80), 1 blue (40,100,200). Non-finite values are grey (150,150,150).
/// Without values the triangles are light blue-grey (205,215,230).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "mesh/mesh.hpp"

namespace aniso {

struct PictureOptions {
  int width = 1000;                   ///< pixels across the mesh's bounding box
  std::string title;                  ///< SVG: the line above the picture (PNG: not drawn)
  std::string legend_label = "quality";  ///< SVG: the colour bar's caption
  double value_min = 0.0;             ///< value shown red
  double value_max = 1.0;             ///< value shown blue
  /// Thin edges; left out automatically when triangles average under 4 pixels across (they
  /// would paint the picture dark).
  bool draw_edges = true;
  /// x0, y0, x1, y1: the rectangle of the plane to draw (x1 > x0, y1 > y0); all zero: the mesh's
  /// bounding box.
  std::array<double, 4> window{};
  bool has_window() const { return window[0] != 0 || window[1] != 0 || window[2] != 0 || window[3] != 0; }
};

using SvgOptions = PictureOptions;

/// t in [0, 1] (clamped; NaN -> grey) to 8-bit RGB, the map described above.
std::array<std::uint8_t, 3> colormap(double t);

/// Writes an SVG picture of a 2D triangle mesh (dim 2; InputError otherwise). `cell_value` has one
/// value per triangle, or is empty (plain fill, no legend). Written whole (temporary + rename).
void write_svg(const std::string& path, const Mesh& planar_mesh,
               const std::vector<double>& cell_value, const PictureOptions& options = {});

/// Writes a PNG raster of the same picture (RGB, 8 bits), with a colour-bar strip on the right
/// when values are given.
void write_png(const std::string& path, const Mesh& planar_mesh,
               const std::vector<double>& cell_value, const PictureOptions& options = {});

/// An RGB raster, row 0 at the top: rgb.size() == 3 * width * height.
struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
};

/// The raster write_png encodes (exposed for tests and other renderers).
RgbImage render_mesh_image(const Mesh& planar_mesh, const std::vector<double>& cell_value,
                           const PictureOptions& options = {});

/// Encodes `image` as PNG: 8-bit RGB, rows unfiltered, deflated by zlib.
void write_png_image(const std::string& path, const RgbImage& image);

}  // namespace aniso
