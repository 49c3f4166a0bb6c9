#pragma once
// The paper's segmenter (§3.2-3.5), registered as "feature": close the holes of an open input,
// compute AGD, reduce the genus to 0, cut off the features one by one, and make one or two disks of
// every feature region according to its profile.

#include <array>
#include <vector>

#include "core/agd.hpp"
#include "core/chart.hpp"
#include "core/hole_filling.hpp"
#include "core/options.hpp"
#include "core/progress.hpp"
#include "segmenters/crease_charts.hpp"
#include "segmenters/crease_profile.hpp"
#include "segmenters/feature_identification.hpp"
#include "segmenters/patch_creation.hpp"
#include "segmenters/seam_straightening.hpp"
#include "segmenters/segmenter.hpp"

namespace fa {

struct FeatureSegmenterOptions {
  AgdOptions agd;                        //!< AGD_2 from 64 fast-marching sources (the geodesics defaults)
  double alpha = 1.1;                    //!< Reeb graph filter of eq. 8 for genus reduction
  FeatureIdentificationOptions features;  //!< threshold 1.4, k = 100, N = 30, eps = 0.02
  PatchCreationOptions patches;
  HoleFillingOptions filling;            //!< filler: subdivided twice, then Laplacian smoothing
  //! Components with fewer faces have no features to find (AGD and the band analysis need a
  //! surface, not a handful of triangles): they become charts bounded by their sharp creases
  //! (segment_by_creases, options `crease_degrees`, `cone_degrees`, `developable_degrees`), or with `small_components:
  //! disk-cut` (or where a crease region cannot be made a disk) one chart cut open by the `disk-cut`
  //! baseline; the diagnostics say which. Pieces of a soup, of a cracked scan or of an assembly of
  //! parts are the usual case.
  int min_component_faces = 64;
  enum class SmallComponents { Creases, DiskCut };
  SmallComponents small_components = SmallComponents::Creases;
  CreaseChartOptions creases;
  //! Larger components that look man-made (measure_crease_profile: options `man_made_flat_share`,
  //! `man_made_sharp_share`, `coplanar_degrees`) get, by default (`split`), the paper's charts with
  //! a distortion budget of `man_made_max_stretch` (Segmentation::max_stretch: the pipeline splits
  //! every chart above it once unfolded, apps/pipeline/chart_budget.hpp); or with `creases` the
  //! crease charts of segment_by_creases (the paper's where a region cannot be made a disk); or
  //! with `paper` the paper's charts as any other component. The diagnostics give both shares and
  //! the choice. bench/RESULTS.md, "Man-made models", has the measurements behind the defaults.
  enum class ManMadeCharts { Split, Creases, Paper };
  ManMadeCharts man_made_charts = ManMadeCharts::Split;
  //! The distortion budget (GL mean E of a chart, as `segmenter.max_stretch`) of a man-made
  //! component's charts with `man_made_charts: split` (default 0.15).
  double man_made_max_stretch = 0.15;
  CreaseProfileOptions man_made;
  //! Charts with fewer input faces are glued to a neighbouring chart when the union stays a disk
  //! (merge_small_charts): the pieces of one or two triangles that filler trimming splits off. 0 or
  //! 1 keeps every chart.
  int min_chart_faces = 3;
  //! The last stage: the borders between charts shortened within a band around them
  //! (segmenters/seam_straightening.hpp; off by default; band of 2 rings, 3 rounds). Not in the paper.
  SeamStraighteningOptions seams;

  //! Reads the YAML `segmenter` section: feature_threshold, bands, gaussian_passes, epsilon,
  //! smoothing_rounds, min_jump, first_peak, max_feature_area, min_feature_area, min_faces, max_features,
  //! min_piece_samples, recut_features, alpha, baseball, join_filled_sides, min_component_faces, small_components
  //! (creases | disk-cut), crease_degrees, cone_degrees, developable_degrees, small_region_share,
  //! merge_cone_degrees, man_made_charts
  //! (split | creases | paper), man_made_max_stretch, man_made_flat_share, man_made_sharp_share,
  //! coplanar_degrees, min_chart_faces,
  //! agd: {n, sources, solver, start, proxy_min_faces, proxy_faces}, filler: {subdivisions, smoothing_iterations},
  //! seams: {straighten, band_rings, rounds}.
  static FeatureSegmenterOptions read(OptionReader& reader);
};

//! Runs the whole segmentation of one connected component. The charts hold every input face
//! exactly once plus the filler faces of the holes that were closed; each is a topological disk.
//! `diagnostics` gets the counts of every stage (regions, charts by profile, cuts, repairs,
//! warnings) and their times in seconds.
Segmentation segment_by_features(const Mesh& component, const FeatureSegmenterOptions& options,
                                 const Progress& progress = {});

//! The seams of a set of charts over `input`: the input edges whose input faces are not joined
//! across that edge inside one chart (vertex pairs, smaller index first, sorted).
std::vector<std::array<int, 2>> chart_seams(const Mesh& input, const std::vector<Chart>& charts);

class FeatureSegmenter : public Segmenter {
 public:
  explicit FeatureSegmenter(FeatureSegmenterOptions options) : options_(std::move(options)) {}
  std::string name() const override { return "feature"; }
  Segmentation segment(const Mesh& component, Progress& progress) const override {
    return segment_by_features(component, options_, progress);
  }
  //! `seed` picks where the AGD sources start when agd.start is `seeded`.
  Segmentation seeded_segment(const Mesh& component, std::uint64_t seed, Progress& progress) const override {
    FeatureSegmenterOptions seeded = options_;
    seeded.agd.seed = seed;
    seeded.features.agd.seed = seed;
    return segment_by_features(component, seeded, progress);
  }
  std::vector<std::string> seeded_choices() const override {
    if (options_.agd.start == AgdStart::Seeded) return {"agd start"};
    return {};
  }

 private:
  FeatureSegmenterOptions options_;
};

}  // namespace fa
