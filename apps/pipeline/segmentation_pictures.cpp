#include "apps/pipeline/segmentation_pictures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "apps/pipeline/png_file.hpp"
#include "core/atomic_file.hpp"
#include "metrics/view_render.hpp"

namespace fa {

Vec3 label_colour(int label) {
  if (label < 0) return Vec3(0.6, 0.6, 0.6);
  const double hue = std::fmod(0.61803398875 * label + 0.05, 1.0) * 6.0;
  const double value = label % 2 == 0 ? 0.95 : 0.78, saturation = label % 3 == 0 ? 0.5 : 0.85;
  const double c = value * saturation, x = c * (1.0 - std::abs(std::fmod(hue, 2.0) - 1.0)), m = value - c;
  const Vec3 sectors[6] = {{c, x, 0}, {x, c, 0}, {0, c, x}, {0, x, c}, {x, 0, c}, {c, 0, x}};
  return sectors[static_cast<int>(hue) % 6] + Vec3::Constant(m);
}

void write_labelled_views_png(const Mesh& mesh, const std::vector<int>& face_label, const std::string& path,
                              const LabelledViewOptions& options) {
  const int size = options.view_size;
  const int width = size * static_cast<int>(options.views.size());
  std::vector<unsigned char> rgb(static_cast<size_t>(width) * size * 3, 255);
  for (size_t view_index = 0; view_index < options.views.size(); ++view_index) {
    const OrthographicCamera camera = OrthographicCamera::looking_at(mesh, options.views[view_index], size);
    const ViewBuffer view = render_view(mesh, camera);
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) {
        const int face = view.face[static_cast<size_t>(y) * size + x];
        if (face < 0) continue;
        // Headlight shading; both sides lit, so open surfaces read too.
        const double light = 0.35 + 0.65 * std::abs(face_normal(mesh, face).dot(camera.direction));
        const Vec3 colour = light * label_colour(face_label[face]);
        const size_t pixel = (static_cast<size_t>(size - 1 - y) * width + view_index * size + x) * 3;
        for (int k = 0; k < 3; ++k)
          rgb[pixel + k] = static_cast<unsigned char>(std::lround(255.0 * std::clamp(colour[k], 0.0, 1.0)));
      }
  }
  write_png_file(path, width, size, rgb);
}

void write_labelled_ply(const Mesh& mesh, const std::vector<int>& face_label, const std::string& path) {
  std::map<std::pair<int, int>, int> copies;  // (vertex, label) -> output vertex
  std::vector<std::pair<int, int>> vertices;
  std::vector<Face> faces(mesh.faces.size());
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const auto key = std::make_pair(mesh.faces[f][k], face_label[f]);
      auto [it, inserted] = copies.emplace(key, static_cast<int>(vertices.size()));
      if (inserted) vertices.push_back(key);
      faces[f][k] = it->second;
    }
  std::ostringstream out;
  out.precision(std::numeric_limits<double>::max_digits10);  // positions as read
  out << "ply\nformat ascii 1.0\nelement vertex " << vertices.size()
      << "\nproperty double x\nproperty double y\nproperty double z\nproperty uchar red\nproperty uchar green\n"
         "property uchar blue\nelement face "
      << faces.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& [v, label] : vertices) {
    const Vec3 colour = 255.0 * label_colour(label);
    out << mesh.positions[v].x() << " " << mesh.positions[v].y() << " " << mesh.positions[v].z() << " "
        << std::lround(colour.x()) << " " << std::lround(colour.y()) << " " << std::lround(colour.z()) << "\n";
  }
  for (const Face& f : faces) out << "3 " << f[0] << " " << f[1] << " " << f[2] << "\n";
  write_file_atomically(path, out.str());
}

}  // namespace fa
