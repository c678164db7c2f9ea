#pragma once
/// Pictures of surface meshes: an orthographic view, flat-shaded triangles with their edges,
/// hidden parts hidden (a depth buffer). What README's surface pictures are made with
/// (`aniso render SURF.mesh -o pic.png [--view AZ EL]`).
#include <string>

#include "io/svg.hpp"
#include "mesh/mesh.hpp"

namespace aniso {

struct SurfaceView {
  double azimuth_deg = 30;    ///< turn about z of the viewer
  double elevation_deg = 35;  ///< height of the viewer above the xy plane
  int width = 1000;           ///< pixels (the height follows the view's aspect)
  bool edges = true;
};

RgbImage render_surface_image(const Mesh& surface, const SurfaceView& view = {});
void write_surface_png(const std::string& path, const Mesh& surface, const SurfaceView& view = {});

}  // namespace aniso
