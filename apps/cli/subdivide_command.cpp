// `featureatlas subdivide IN -o OUT.ply --levels K`: the mesh, checked and repaired as `unwrap`
// reads it, after K rounds of Loop subdivision (×4^K faces), written as a binary PLY with double
// positions. The scale benchmark makes its large meshes with it.

#include <iostream>
#include <string>

#include "apps/cli/command.hpp"
#include "core/errors.hpp"
#include "core/loop_subdivision.hpp"
#include "core/mesh_io.hpp"
#include "core/ply_writer.hpp"
#include "core/validation.hpp"

namespace fa::cli {
namespace {

struct SubdivideCommandOptions {
  std::string input, output;
  int levels = 1;
};

void run(const SubdivideCommandOptions& o) {
  if (file_extension(o.output) != "ply") throw InputError(o.output + ": subdivide writes PLY; name the output *.ply");
  const Mesh mesh = load_mesh(o.input).mesh;
  Mesh subdivided;
  try {
    subdivided = loop_subdivide(mesh, o.levels);
  } catch (const InputError& e) {
    throw InputError(o.input + ": " + e.what());
  }
  write_ply(o.output, subdivided, {}, {});
  if (!global_options().quiet)
    std::cerr << o.input << ": " << mesh.num_faces() << " faces -> " << subdivided.num_faces() << " faces after "
              << o.levels << " Loop level(s); wrote " << o.output << "\n";
}

const CommandRegistrar registrar([](CLI::App& program) {
  auto options = std::make_shared<SubdivideCommandOptions>();
  Command command;
  command.app = program.add_subcommand("subdivide", "Loop subdivision of a mesh (x4 faces per level), written as PLY");
  command.app->add_option("input", options->input, "mesh file (obj, off, ply, stl)")->required();
  command.app->add_option("-o,--output", options->output, "output PLY file (binary, double positions)")->required();
  command.app->add_option("--levels", options->levels, "rounds of subdivision")
      ->capture_default_str()
      ->check(CLI::Range(0, 6));
  command.run = [options] { run(*options); };
  return command;
});

}  // namespace
}  // namespace fa::cli
