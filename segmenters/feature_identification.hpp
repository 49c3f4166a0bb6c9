#pragma once
// Feature identification (paper §3.3): a genus-0 surface is cut into feature regions, one
// protrusion at a time. For a tip p (a local maximum of AGD above the threshold) the separating
// region R is found from the band areas of the distance from p, collapsed to its skeleton, the
// loops that cannot separate p's feature dropped, the remaining cycle shortened and smoothed twice
// (Fig. 7), and the surface cut along it; both holes are filled with flagged filler faces and the
// two surfaces are processed again, until no surface has a feature left.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/agd.hpp"
#include "core/chart.hpp"
#include "core/geodesic_solver.hpp"
#include "core/hole_filling.hpp"
#include "core/progress.hpp"
#include "core/topology.hpp"
#include "segmenters/piece_agd.hpp"
#include "segmenters/separating_region.hpp"

namespace fa {

struct FeatureIdentificationOptions {
  double threshold = kAgdFeatureThreshold;  //!< tips are AGD maxima above it (paper: 1.4)
  SeparatingRegionOptions region;           //!< k = 100, N = 30, eps = 0.02, min_jump, first_peak
  int smoothing_rounds = 2;                 //!< repetitions of the t1/t2 shortening (paper: twice)
  //! The tip's side of the cycle must not be larger than this fraction of the surface's area: a
  //! feature is a protrusion, not the body.
  double max_feature_area = 0.5;
  //! A feature smaller than this fraction of the whole surface's area is not cut off: the AGD
  //! threshold measures how far a tip is from the rest, not how big its protrusion is, and a
  //! scanned model (the dragon's claws and scales) has many tiny spikes far from the centre.
  //! (Not in the paper; 0 turns it off.)
  double min_feature_area = 0.001;
  int min_faces = 20;     //!< both sides of a cut need at least this many faces
  //! Whether a feature that was cut off is searched for features of its own. The paper repeats
  //! the identification "for the resulting surfaces"; on limbs with joints (the dinosaur's arms)
  //! that cuts every limb into several pieces, far more patches than the paper's Table I, so by
  //! default only the rest of the body is searched again. Each AGD maximum on the body is still
  //! cut at its own nearest junction, so nested features (ears on a head) come off one by one.
  bool recut_features = false;
  int max_features = 64;  //!< at most this many cuts in all (a bound, never reached on sane input)
  AgdOptions agd;          //!< AGD of every surface on the way
  //! A piece is covered by the cells of the whole surface's AGD samples that meet it (see
  //! segmenters/piece_agd.hpp). Where fewer than this many meet it, the quadrature is too coarse
  //! (a cow's horn), and the piece gets AGD from this many samples of its own.
  int min_piece_samples = 16;
  HoleFillingOptions filling;
};

//! One feature region: a closed genus-0 surface (input faces and filler faces) and its AGD.
struct FeatureRegion {
  TrackedMesh surface;
  std::vector<double> agd;  //!< #V of surface.mesh
  int tip_source = -1;      //!< the input vertex of the tip that cut this feature off, -1 for the body
};

struct FeatureIdentificationReport {
  int cuts = 0;                   //!< features cut off
  int tips_examined = 0;          //!< tips for which a separating cycle was sought
  int rejected_no_jump = 0;       //!< tips whose band areas have no significant jump
  int rejected_too_large = 0;     //!< cycles whose tip side was larger than max_feature_area
  int rejected_too_small = 0;     //!< cycles with a side of fewer than min_faces faces or a feature
                                  //!< below min_feature_area
  int no_cycle = 0;               //!< tips whose separating cycle could not be found (left uncut)
  int smoothing_skipped = 0;      //!< t1/t2 rounds that could not improve the cycle (rho kept)
  std::vector<std::string> warnings;
  nlohmann::json to_json() const;
};

//! What the search for one tip's separating cycle found.
struct SeparatingCycleSearch {
  SeparatingLevel level;      //!< m and the band areas
  std::vector<int> region;    //!< faces of R
  int skeleton_loops = 0;     //!< loops of R's skeleton
  int inner_loops = 0;        //!< reachable loops dropped for their higher mean AGD
  std::vector<int> rho;       //!< the separating cycle before shortening
  std::vector<int> gamma;     //!< after shortening (empty when none was found)
  int smoothing_skipped = 0;  //!< rounds that kept the cycle as it was
  //! Why no cycle was found: "" on success, else "no jump" (the band areas do not jump: not a
  //! feature), "no separating loop" (R's skeleton does not separate the tip) or "cycle not simple".
  std::string failure;
};

//! §3.3 steps 1-3 for one tip: separating level, region, skeleton, rho, and gamma. `distance`
//! is the geodesic distance from the tip (#V).
SeparatingCycleSearch find_separating_cycle(const Mesh& mesh, const Topology& topology,
                                            const std::vector<double>& agd, const std::vector<double>& distance,
                                            int tip, const FeatureIdentificationOptions& options);

//! Step 3 once: the t1/t2 construction of Fig. 7 applied to the cycle `rho` around `tip`. t1 is
//! the vertex of rho nearest the tip; t2 the nearest among the vertices at least a quarter of the
//! loop's length away from t1 along rho (either way), so the two tip paths split the feature's
//! side into two parts. Returns the new cycle, or empty when the construction does not apply
//! (the two paths do not split the side in two).
std::vector<int> shorten_separating_cycle(const Mesh& mesh, const Topology& topology, int tip,
                                          const std::vector<int>& rho, const std::vector<double>& distance);

//! Cuts `surface` (closed, genus 0) into feature regions, in the order they were finished (a
//! surface is finished when none of its tips gives an acceptable cut). A tip whose separating cycle
//! cannot be found stays uncut with a warning in the report. The AGD of every piece comes from
//! `samples`, taken on the surface that `surface` was cut from (or on `surface` itself), whose
//! vertex_source names the same input vertices.
//! \throw TopologyError when `surface` is not a closed connected surface.
std::vector<FeatureRegion> identify_features(TrackedMesh surface, const PieceAgd& samples,
                                             const FeatureIdentificationOptions& options,
                                             FeatureIdentificationReport& report, const Progress& progress = {});

//! The same with AGD samples (options.agd) taken on `surface` itself.
std::vector<FeatureRegion> identify_features(TrackedMesh surface, const FeatureIdentificationOptions& options,
                                             FeatureIdentificationReport& report, const Progress& progress = {});

}  // namespace fa
