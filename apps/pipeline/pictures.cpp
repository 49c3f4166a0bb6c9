#include "apps/pipeline/pictures.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "apps/pipeline/png_file.hpp"
#include "core/errors.hpp"
#include "core/triangle_raster.hpp"
#include "core/validation.hpp"
#include "metrics/checker_signal.hpp"
#include "metrics/texture_bake.hpp"
#include "metrics/view_render.hpp"

namespace fa {
namespace {

//! An 8-bit RGB image, row 0 at the top (PNG order).
struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
  Image(int w, int h, unsigned char grey) : width(w), height(h), rgb(static_cast<size_t>(w) * h * 3, grey) {}
  void set(int x, int y, const Vec3& colour) {
    for (int k = 0; k < 3; ++k)
      rgb[(static_cast<size_t>(y) * width + x) * 3 + k] =
          static_cast<unsigned char>(std::lround(255.0 * std::clamp(colour[k], 0.0, 1.0)));
  }
};

void write_png(const Image& image, const std::string& path) {
  write_png_file(path, image.width, image.height, image.rgb);
}

//! Area-weighted vertex normals, so the normal map and the shading are smooth inside charts.
std::vector<Vec3> vertex_normals(const Mesh& mesh) {
  std::vector<Vec3> normals(mesh.positions.size(), Vec3::Zero());
  for (const Face& f : mesh.faces) {
    const Vec3 n =
        (mesh.positions[f[1]] - mesh.positions[f[0]]).cross(mesh.positions[f[2]] - mesh.positions[f[0]]);
    for (int v : f) normals[v] += n;
  }
  for (Vec3& n : normals)
    if (n.norm() > 0.0) n.normalize();
  return normals;
}

Vec3 normal_at(const Mesh& mesh, const std::vector<Vec3>& normals, int face, const Vec3& w) {
  const Face& f = mesh.faces[face];
  const Vec3 n = w[0] * normals[f[0]] + w[1] * normals[f[1]] + w[2] * normals[f[2]];
  return n.norm() > 0.0 ? Vec3(n.normalized()) : face_normal(mesh, face);
}

//! Well separated colours: hues stepped by the golden angle, alternating in brightness.
Vec3 chart_colour(int chart) {
  const double hue = std::fmod(0.61803398875 * chart + 0.1, 1.0) * 6.0;
  const double value = chart % 2 == 0 ? 0.95 : 0.75, saturation = chart % 3 == 0 ? 0.55 : 0.8;
  const double c = value * saturation, x = c * (1.0 - std::abs(std::fmod(hue, 2.0) - 1.0)), m = value - c;
  const int sector = static_cast<int>(hue) % 6;
  const Vec3 rgb[6] = {{c, x, 0}, {x, c, 0}, {0, c, x}, {0, x, c}, {x, 0, c}, {c, 0, x}};
  return rgb[sector] + Vec3::Constant(m);
}

//! The texture space of the atlas: every texel covered by a uv triangle gets `colour(face, w)`.
template <class Colour>
Image atlas_image(const Atlas& atlas, int size, Colour&& colour) {
  Image image(size, size, 24);
  // Zero-area faces put back after validation (restore_faces.hpp) may sit over a neighbour's UV
  // triangle; they have no surface to show, so they must not paint over it.
  const double diagonal = bounding_box(atlas.mesh).diagonal();
  const double min_area = ValidationOptions{}.zero_area_tolerance * diagonal * diagonal;
  for (int f = 0; f < atlas.mesh.num_faces(); ++f) {
    if (face_area(atlas.mesh, f) <= min_area) continue;
    Vec2 t[3];
    for (int k = 0; k < 3; ++k) t[k] = atlas.uv[atlas.uv_faces[f][k]] * size;
    rasterize_pixel_centres(t[0], t[1], t[2], size, size,
                            [&](int x, int y, const Vec3& w) { image.set(x, size - 1 - y, colour(f, w)); });
  }
  return image;
}

//! A camera from `direction` framing the projection of the mesh tightly (the metric's cameras
//! frame the bounding sphere, which leaves a model small in most views).
OrthographicCamera framing_camera(const Mesh& mesh, const Vec3& direction, int size) {
  OrthographicCamera camera = OrthographicCamera::looking_at(mesh, direction, size);
  Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const Face& f : mesh.faces)
    for (int v : f) {
      const Vec3 q = mesh.positions[v] - camera.centre;
      const Vec2 screen(q.dot(camera.right), q.dot(camera.up));
      lo = lo.cwiseMin(screen);
      hi = hi.cwiseMax(screen);
    }
  if (!(hi.x() >= lo.x())) return camera;
  const Vec2 middle = 0.5 * (lo + hi);
  camera.centre += middle.x() * camera.right + middle.y() * camera.up;
  camera.radius = std::max(1e-300, 0.52 * (hi - lo).maxCoeff());
  return camera;
}

//! The model from each view, side by side, shaded by `colour(face, w)` times a headlight term.
template <class Colour>
Image model_image(const Mesh& mesh, const std::vector<Vec3>& normals, const PictureOptions& options,
                  Colour&& colour) {
  const int size = options.view_size;
  Image image(size * static_cast<int>(options.views.size()), size, 255);
  for (size_t v = 0; v < options.views.size(); ++v) {
    const ViewBuffer view = render_view(mesh, framing_camera(mesh, options.views[v], size));
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) {
        const size_t i = static_cast<size_t>(y) * size + x;
        if (view.face[i] < 0) continue;
        const Vec3 n = normal_at(mesh, normals, view.face[i], view.barycentric[i]);
        const double light = 0.3 + 0.7 * std::abs(n.dot(view.camera.direction));
        image.set(static_cast<int>(v) * size + x, size - 1 - y,
                  light * colour(view.face[i], view.barycentric[i]));
      }
  }
  return image;
}

}  // namespace

std::vector<std::string> write_pictures(const Atlas& atlas, const std::string& directory,
                                        const PictureOptions& options) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error) throw InputError("pictures: cannot create directory '" + directory + "': " + error.message());
  if (atlas.uv_faces.size() != atlas.mesh.faces.size())
    throw InputError("pictures: the atlas has " + std::to_string(atlas.uv_faces.size()) + " uv faces for " +
                     std::to_string(atlas.mesh.faces.size()) + " faces");
  const Mesh& mesh = atlas.mesh;
  const std::vector<Vec3> normals = vertex_normals(mesh);
  const CheckerSignal checker(bounding_box(mesh));
  BakeOptions bake;
  bake.size = options.texture_size;
  const Texture texture = bake_texture(
      mesh, atlas.uv, atlas.uv_faces, [&](const Vec3& p) { return checker(p); }, bake);
  auto point = [&](int face, const Vec3& w) {
    const Face& f = mesh.faces[face];
    return Vec3(w[0] * mesh.positions[f[0]] + w[1] * mesh.positions[f[1]] + w[2] * mesh.positions[f[2]]);
  };
  auto uv = [&](int face, const Vec3& w) {
    const Face& f = atlas.uv_faces[face];
    return Vec2(w[0] * atlas.uv[f[0]] + w[1] * atlas.uv[f[1]] + w[2] * atlas.uv[f[2]]);
  };

  const std::filesystem::path dir(directory);
  std::vector<std::string> written;
  auto save = [&](const Image& image, const std::string& name) {
    written.push_back((dir / name).string());
    write_png(image, written.back());
  };
  save(atlas_image(
           atlas, options.texture_size,
           [&](int f, const Vec3& w) { return Vec3(0.5 * (normal_at(mesh, normals, f, w) + Vec3::Ones())); }),
       "atlas_normal_map.png");
  Image checker_image(options.texture_size, options.texture_size, 0);
  for (int y = 0; y < texture.size; ++y)
    for (int x = 0; x < texture.size; ++x)
      checker_image.set(x, texture.size - 1 - y, texture.at(x, y).cast<double>());
  save(checker_image, "atlas_checker.png");
  save(model_image(mesh, normals, options,
                   [&](int f, const Vec3&) {
                     return chart_colour(atlas.face_chart.empty() ? 0 : atlas.face_chart[f]);
                   }),
       "model_charts.png");
  save(model_image(mesh, normals, options, [&](int f, const Vec3& w) { return texture.bilinear(uv(f, w)); }),
       "model_textured.png");
  save(model_image(mesh, normals, options, [&](int f, const Vec3& w) { return checker(point(f, w)); }),
       "model_signal.png");
  return written;
}

}  // namespace fa
