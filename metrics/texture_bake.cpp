#include "metrics/texture_bake.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"
#include "core/triangle_raster.hpp"

namespace fa {

UvFrame UvFrame::bounding_square(const std::vector<Vec2>& uv) {
  if (uv.empty()) return {};
  Vec2 lo = uv.front(), hi = uv.front();
  for (const Vec2& p : uv) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double side = (hi - lo).maxCoeff();
  if (!(side > 0.0)) return {};
  return {lo, side};
}

Vec3 Texture::bilinear(const Vec2& uv) const {
  const Vec2 t = (uv - frame.origin) / frame.side * size - Vec2(0.5, 0.5);
  const double fx = std::floor(t.x()), fy = std::floor(t.y());
  const double wx = t.x() - fx, wy = t.y() - fy;
  auto texel = [&](double x, double y) -> Vec3 {
    const int cx = std::clamp(static_cast<int>(x), 0, size - 1);
    const int cy = std::clamp(static_cast<int>(y), 0, size - 1);
    return at(cx, cy).cast<double>();
  };
  // Clamp the integer part far outside so the int conversion cannot overflow.
  const double x0 = std::clamp(fx, -1.0, static_cast<double>(size)),
               y0 = std::clamp(fy, -1.0, static_cast<double>(size));
  return (1 - wy) * ((1 - wx) * texel(x0, y0) + wx * texel(x0 + 1, y0)) +
         wy * ((1 - wx) * texel(x0, y0 + 1) + wx * texel(x0 + 1, y0 + 1));
}

void pad_texture(Texture& texture, int passes) {
  const int size = texture.size;
  std::vector<std::uint8_t> filled = texture.covered;
  for (int pass = 0; pass < passes; ++pass) {
    std::vector<std::uint8_t> next = filled;
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) {
        if (filled[static_cast<size_t>(y) * size + x]) continue;
        Eigen::Vector3f sum = Eigen::Vector3f::Zero();
        int count = 0;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int nx = x + dx, ny = y + dy;
            if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= size || ny >= size) continue;
            if (!filled[static_cast<size_t>(ny) * size + nx]) continue;
            sum += texture.at(nx, ny);
            ++count;
          }
        if (count == 0) continue;
        texture.at(x, y) = sum / static_cast<float>(count);
        next[static_cast<size_t>(y) * size + x] = 1;
      }
    filled.swap(next);
  }
}

Texture bake_texture(const Mesh& mesh, const std::vector<Vec2>& uv, const std::vector<Face>& uv_faces,
                     const SurfaceSignal& signal, const BakeOptions& options) {
  if (options.size < 1) throw ConfigError("texture bake: size must be positive");
  if (uv_faces.size() != mesh.faces.size())
    throw InputError("texture bake: " + std::to_string(uv_faces.size()) + " uv faces for " +
                     std::to_string(mesh.faces.size()) + " faces");
  Texture texture;
  texture.size = options.size;
  texture.frame = options.frame;
  const size_t count = static_cast<size_t>(options.size) * options.size;
  texture.texels.assign(count, Eigen::Vector3f::Zero());
  texture.covered.assign(count, 0);
  const double scale = options.size / options.frame.side;
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const Face& face = mesh.faces[f];
    const Face& corners = uv_faces[f];
    Vec2 t[3];
    for (int k = 0; k < 3; ++k) t[k] = (uv.at(corners[k]) - options.frame.origin) * scale;
    rasterize_pixel_centres(t[0], t[1], t[2], options.size, options.size, [&](int x, int y, const Vec3& w) {
      const Vec3 p =
          w[0] * mesh.positions[face[0]] + w[1] * mesh.positions[face[1]] + w[2] * mesh.positions[face[2]];
      texture.at(x, y) = signal(p).cast<float>();
      texture.covered[static_cast<size_t>(y) * options.size + x] = 1;
    });
  }
  pad_texture(texture, options.padding_passes);
  return texture;
}

}  // namespace fa
