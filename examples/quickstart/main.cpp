// quickstart MESH OUT: the atlas of a mesh file with the built-in configuration (configs/paper.yaml),
// written as OUT's extension says (.obj, .gltf or .glb), and how many charts it has.

#include <algorithm>
#include <cstdio>
#include <string>

#include <featureatlas/featureatlas.hpp>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s MESH OUT\n", argv[0]);
    return 2;
  }
  try {
    fa::UnwrapSettings settings;
    settings.config.overrides = {"quality.image_error.enabled=false"};  // as the CLI's --set
    const fa::UnwrapResult atlas = fa::unwrap(std::string(argv[1]), settings);
    fa::write_atlas(atlas, argv[2]);
    const int charts = atlas.chart.empty() ? 0 : *std::max_element(atlas.chart.begin(), atlas.chart.end()) + 1;
    std::printf("%s: %zu triangles, %zu uvs, %d charts\n", argv[2], atlas.faces.size() / 3, atlas.uv.size() / 2, charts);
  } catch (const fa::Error& e) {  // InputError, ConfigError, ...: the message names the problem
    std::fprintf(stderr, "quickstart: %s\n", e.what());
    return 1;
  }
  return 0;
}
