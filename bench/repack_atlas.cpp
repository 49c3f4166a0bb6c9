// Packs the charts of finished atlases again, so that packer settings can be compared on the real
// charts of a model without segmenting and unfolding it each time:
//   build/bench/repack_atlas 'PACKER_YAML' ATLAS.obj [ATLAS.obj ...]
// ATLAS.obj is what `featureatlas unwrap` writes (v, vt, f v/vt); a chart is a set of faces
// connected through shared vt indices, its 3D surface the faces' positions. The packer normalizes
// every chart's scale and turn anyway, so where the atlas had placed a chart does not matter.
// Prints, per file, the packer's figures, its wall time and a hash of the packed uvs (uv_hash:
// equal for two builds that lay the charts out alike).

#include <chrono>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iostream>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#include "apps/pipeline/builtin.hpp"
#include "core/errors.hpp"
#include "core/union_find.hpp"
#include "solvers/pack/packer.hpp"

namespace fa {
namespace {

std::vector<ChartUV> read_atlas_charts(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot be opened");
  std::vector<Vec3> positions;
  std::vector<Vec2> uvs;
  std::vector<std::array<std::array<int, 2>, 3>> corners;  // (position, uv) per corner
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string tag;
    words >> tag;
    if (tag == "v") {
      Vec3 p;
      words >> p.x() >> p.y() >> p.z();
      positions.push_back(p);
    } else if (tag == "vt") {
      Vec2 t;
      words >> t.x() >> t.y();
      uvs.push_back(t);
    } else if (tag == "f") {
      std::array<std::array<int, 2>, 3> face{};
      for (auto& corner : face) {
        std::string word;
        words >> word;
        const size_t slash = word.find('/');
        if (slash == std::string::npos) throw InputError(path + ": a face without texture coordinates");
        corner = {std::stoi(word.substr(0, slash)) - 1, std::stoi(word.substr(slash + 1)) - 1};
      }
      corners.push_back(face);
    }
  }
  UnionFind charts_of_uvs(static_cast<int>(uvs.size()));
  for (const auto& face : corners)
    for (int k = 1; k < 3; ++k) charts_of_uvs.unite(face[k][1], face[0][1]);
  std::vector<int> chart_of(uvs.size(), -1), local(uvs.size(), -1);
  std::vector<Mesh> meshes;
  std::vector<std::vector<Vec2>> chart_uvs;
  for (const auto& face : corners) {
    const int root = charts_of_uvs.find(face[0][1]);
    if (chart_of[root] < 0) {
      chart_of[root] = static_cast<int>(meshes.size());
      meshes.emplace_back();
      chart_uvs.emplace_back();
    }
    const int c = chart_of[root];
    Face indices;
    for (int k = 0; k < 3; ++k) {
      const int t = face[k][1];
      if (local[t] < 0) {
        local[t] = static_cast<int>(meshes[c].positions.size());
        meshes[c].positions.push_back(positions.at(face[k][0]));
        chart_uvs[c].push_back(uvs[t]);
      }
      indices[k] = local[t];
    }
    meshes[c].faces.push_back(indices);
  }
  std::vector<ChartUV> charts(meshes.size());
  for (size_t c = 0; c < meshes.size(); ++c) {
    static_cast<TrackedMesh&>(charts[c].chart) = TrackedMesh::from_input(std::move(meshes[c]));
    charts[c].uv = std::move(chart_uvs[c]);
  }
  return charts;
}

}  // namespace

//! FNV-1a over the bytes of every packed uv, so that two builds' layouts compare in one figure.
std::string uv_hash(const std::vector<ChartUV>& charts) {
  std::uint64_t hash = 1469598103934665603ull;
  for (const ChartUV& chart : charts)
    for (const Vec2& uv : chart.uv)
      for (const double value : {uv.x(), uv.y()}) {
        unsigned char bytes[sizeof(double)];
        std::memcpy(bytes, &value, sizeof(double));
        for (const unsigned char byte : bytes) hash = (hash ^ byte) * 1099511628211ull;
      }
  std::ostringstream text;
  text << std::hex << hash;
  return text.str();
}

}  // namespace fa

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: repack_atlas 'PACKER_YAML' ATLAS.obj [ATLAS.obj ...]\n";
    return 2;
  }
  try {
    fa::register_builtin_plugins();
    const YAML::Node config = YAML::Load(argv[1]);
    const auto packer = fa::PackerRegistry::instance().create(config, "packer");
    for (int i = 2; i < argc; ++i) {
      std::vector<fa::ChartUV> charts = fa::read_atlas_charts(argv[i]);
      fa::Progress quiet;
      const auto start = std::chrono::steady_clock::now();
      nlohmann::json figures = packer->pack(charts, quiet);
      figures["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      figures["uv_hash"] = fa::uv_hash(charts);
      std::cout << argv[i] << " " << figures.dump() << "\n";
    }
  } catch (const std::exception& error) {
    std::cerr << "repack_atlas: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
