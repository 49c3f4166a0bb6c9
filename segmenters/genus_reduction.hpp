#pragma once
// Genus reduction (§3.4 of Zhang et al. 2005): every handle of a closed surface is cut along a
// short nonseparating cycle found from the AGD Reeb graph, and both holes are filled with
// flagged filler, until every component has genus 0.
//
// Per handle: a merging saddle q of the Reeb graph and its splitting saddle p (the latest common
// ancestor of q's two parents) give the basis loop ρ, made of the two shortest graph paths from p
// to q. Region growing from ρ to both of its sides, in increasing distance from p, runs until the
// two fronts meet at r; the shortest paths from r back to ρ inside each side's region, joined
// where they reach ρ, form the cut cycle γ.
//
// Fallbacks, each counted in the report: when no merging saddle's Reeb graph loop contains a
// nonseparating simple cycle (the arc paths of a handle can collapse where its saddles touch, e.g.
// on plateaus of the function), ρ is the shortest nonseparating loop through the first merging
// saddle's triangle (Erickson & Whittlesey's tree-cotree, core/nonseparating_loop.hpp); when the
// fronts give no simple nonseparating γ, γ = ρ. Not in the paper, on by default
// (shorten_at_meeting_point): γ is replaced by the shortest nonseparating loop through r when
// that is shorter.

#include <array>
#include <vector>

#include "core/chart.hpp"
#include "core/hole_filling.hpp"
#include "core/progress.hpp"
#include "core/reeb_graph.hpp"

namespace fa {

struct GenusReductionOptions {
  ReebGraphOptions reeb;        //!< the α filter of the Reeb graph (paths are always embedded)
  HoleFillingOptions filling;   //!< how the two holes of every cut are filled
  //! Not in the paper: replace γ by the shortest nonseparating loop through the meeting point r
  //! (shortest_nonseparating_loop) when that is shorter. The fronts' γ can go the long way round
  //! a handle (the inner equator of a torus, along a knotted tube: 3-5 times a meridian), because
  //! ρ's arc paths may run along fronts; the loop through r stays at the same place on the handle.
  //! false: the paper's γ.
  bool shorten_at_meeting_point = true;
};

//! One cut.
struct GenusCut {
  int component = -1;                    //!< component of the surface (connected_components order)
  std::vector<Vec3> cycle;               //!< the cut cycle γ as closed polyline (first point not repeated)
  std::vector<int> cycle_sources;        //!< per cycle point: vertex of the input mesh, -1 on earlier filler
  std::vector<Vec3> basis_loop;          //!< ρ, the Reeb graph loop it was derived from
  Vec3 merging_saddle = Vec3::Zero();    //!< q
  Vec3 splitting_saddle = Vec3::Zero();  //!< p
  Vec3 meeting_point = Vec3::Zero();     //!< r
  double length = 0.0;                   //!< length of γ
  bool from_fronts = true;               //!< false when γ fell back to ρ itself (fronts gave no simple cycle)
  //! False when no Reeb graph loop gave ρ and it is instead the shortest nonseparating loop
  //! through the merging saddle's triangle (shortest_nonseparating_loop, tree-cotree).
  bool basis_from_reeb_graph = true;
  //! True when γ is the shortest nonseparating loop through r, shorter than the fronts' cycle
  //! (GenusReductionOptions::shorten_at_meeting_point).
  bool shortened = false;
};

struct GenusReductionReport {
  std::vector<int> initial_genus;  //!< per component of the input
  std::vector<GenusCut> cuts;      //!< in the order they were made
  std::vector<double> values;      //!< #V of the result: the function carried over (see reduce_genus)
  double reeb_graph_seconds = 0.0; //!< wall time spent building Reeb graphs (one per cut)
};

//! Cuts `mesh` until every component has genus 0 and fills every hole. Open input is closed
//! first (close_boundaries). `values` (#V of mesh, e.g. AGD) drives the Reeb graph; copies made by
//! cutting inherit it and filler vertices get the mean over their hole's boundary.
//! \throw InputError when values has the wrong size; TopologyError naming the component when it
//! is not a closed oriented manifold or a handle cannot be cut (never loops forever: one cut per
//! handle, each checked to lower the genus by exactly one).
TrackedMesh reduce_genus(TrackedMesh mesh, const std::vector<double>& values, const GenusReductionOptions& options = {},
                         GenusReductionReport* report = nullptr, const Progress& progress = Progress());

}  // namespace fa
