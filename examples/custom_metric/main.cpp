// custom_metric MESH CONFIG.yaml OUT.obj: adds the MIPS stretch metric (mips_metric.hpp) to an
// installed featureatlas, builds the atlas of MESH with the configuration (mips.yaml names the
// metric: `parameterizer.metric: mips`), writes it and checks what it reports: every chart was
// optimized without raising the MIPS energy, and the atlas's MIPS figure is that of a map (≥ 1).

#include <cstdio>
#include <string>

#include <featureatlas/featureatlas.hpp>
#include <nlohmann/json.hpp>

#include "mips_metric.hpp"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s MESH CONFIG.yaml OUT.obj\n", argv[0]);
    return 2;
  }
  register_mips_metric();
  try {
    fa::UnwrapSettings settings;
    settings.config.file = argv[2];
    const fa::UnwrapResult atlas = fa::unwrap(std::string(argv[1]), settings);
    fa::write_atlas(atlas, argv[3]);

    const nlohmann::json report = nlohmann::json::parse(atlas.report);
    bool ok = true;
    for (const nlohmann::json& chart : report["parameterize_charts"])
      if (chart.contains("final_energy") && !(chart["final_energy"].get<double>() <= chart["initial_energy"].get<double>())) {
        std::fprintf(stderr, "chart %d: the MIPS energy rose\n", chart["chart"].get<int>());
        ok = false;
      }
    const nlohmann::json& mips = report["stretch"]["metrics"]["mips"];
    const double mips_mean = mips.is_object() ? mips["mean"].get<double>() : 0.0;
    if (!(mips_mean >= 1.0)) {
      std::fprintf(stderr, "the report has no MIPS figure of at least 1 (%g)\n", mips_mean);
      ok = false;
    }
    std::printf("%s: %d charts, MIPS mean %.4f, GL mean E %.4f\n", argv[3], report["charts"].get<int>(), mips_mean,
                report["stretch"]["gl_mean_E"].get<double>());
    return ok ? 0 : 1;
  } catch (const fa::Error& e) {
    std::fprintf(stderr, "custom_metric: error: %s\n", e.what());
    return 2;
  }
}
