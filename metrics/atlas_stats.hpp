#pragma once
// Stretch figures of a whole atlas (or of a set of charts) for the report. Exactly how each
// number is computed is written down in README.md, section "Stretch figures".

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/chart.hpp"
#include "metrics/stretch_metric.hpp"

namespace fa {

struct StretchStatsOptions {
  //! Registered StretchMetric names to summarize (default: all five).
  std::vector<std::string> metrics = {"green-lagrange", "sander-l2", "sander-linf", "sorkine", "symmetric-dirichlet"};
  //! A UV triangle is degenerate when ρ²·|A_UV| ≤ this · A_3D (default 1e-12); degenerate
  //! triangles are counted but left out of every mean, maximum and percentile.
  double degenerate_area_ratio = 1e-12;
};

//! One metric over the atlas; every average is weighted by 3D triangle area.
struct MetricStats {
  std::string metric;
  double mean = 0.0;  //!< Σ A·figure / Σ A
  double rms = 0.0;   //!< sqrt(Σ A·figure² / Σ A)
  double norm = 0.0;  //!< figure(Σ A·density / Σ A): Sander's mesh norm for sander-*, √(mean E²) for GL
  double max = 0.0;
  double p95 = 0.0;   //!< smallest figure below which at least 95% of the area lies
};

struct AtlasStretchStats {
  int triangles = 0;   //!< input triangles measured (filler faces never count)
  double rho = 1.0;    //!< eq. 16 over all measured triangles: sqrt(Σ A_3D / Σ |A_UV|)
  int flipped = 0;     //!< signed UV area opposite to the majority of its chart
  int degenerate = 0;  //!< see StretchStatsOptions::degenerate_area_ratio
  double gl_mean_e = 0.0;  //!< PEERS "GL mean E": Σ A·E_t / Σ A
  double gl_conformal_mean = 0.0;  //!< Σ A·E_conformal / Σ A (eq. 19's first half, square-rooted)
  double gl_area_mean = 0.0;       //!< Σ A·E_area / Σ A
  double sander_l2 = 0.0;  //!< PEERS "Sander L2": sqrt(Σ A·(a+c)/2 / Σ A)
  std::vector<MetricStats> metrics;
  nlohmann::json to_json() const;
};

//! One measured triangle: its 3D shape, its UV corners and the chart it belongs to.
struct StretchSample {
  SurfaceTriangle surface;
  UVTriangle uv;
  int chart = 0;
};

//! The figures over any set of triangles; ρ is computed over all of them together.
AtlasStretchStats measure_stretch(const std::vector<StretchSample>& samples, const StretchStatsOptions& options = {});

//! Over the input (non-filler) faces of `charts`, each chart numbered by its index.
AtlasStretchStats measure_stretch(const std::vector<ChartUV>& charts, const StretchStatsOptions& options = {});

//! Over the input faces of one chart, with the chart's own ρ.
AtlasStretchStats measure_stretch(const ChartUV& chart, const StretchStatsOptions& options = {});

//! Over an atlas: positions and faces of `mesh`, texture corners `uv[uv_faces[f][k]]`, charts
//! `face_chart[f]` (all #F).
AtlasStretchStats measure_stretch(const Mesh& mesh, const std::vector<Vec2>& uv, const std::vector<Face>& uv_faces,
                                  const std::vector<int>& face_chart, const StretchStatsOptions& options = {});

}  // namespace fa
