#pragma once
/// Internal to src/io: what the SVG and PNG pictures share (layout, checks, colours).
#include <string>
#include <vector>

#include "io/svg.hpp"

namespace aniso::io_detail {

/// Maps mesh coordinates to picture pixels (y pointing down): the bounding box of the mesh (or
/// the options' window) is scaled to `width` pixels (height capped at 4x the width), placed at
/// (left, top).
struct PictureLayout {
  double xmin = 0, ymax = 0, scale = 1;
  double left = 0, top = 0;
  int width = 0, height = 0;  ///< size of the mesh area in pixels
  double px(double x) const { return left + (x - xmin) * scale; }
  double py(double y) const { return top + (ymax - y) * scale; }
};

PictureLayout picture_layout(const Mesh& mesh, const PictureOptions& options, double left, double top);

/// Whether triangle t's pixel bounding box meets the drawn area (everything does without a window).
bool triangle_in_view(const Mesh& mesh, Index t, const PictureLayout& layout);
/// The same for the segment ab.
bool segment_in_view(const double* a, const double* b, const PictureLayout& layout);

/// InputError unless the mesh is planar with triangles; InternalError if the values do not match.
void check_picture_input(const std::string& path, const Mesh& mesh,
                         const std::vector<double>& cell_value, const PictureOptions& options);

/// Whether thin edges are drawn: asked for, and the triangles in view average at least 4 pixels
/// across.
bool edges_visible(const Mesh& mesh, const PictureLayout& layout, const PictureOptions& options);

/// Fill colour of triangle t.
std::array<std::uint8_t, 3> cell_colour(const std::vector<double>& cell_value, Index t,
                                        const PictureOptions& options);

}  // namespace aniso::io_detail
