// Opt-in repair of an input surface (issue 12): the surfaces users bring (scans, CAD
// exports, STL files) are often slightly open, duplicated, inconsistently oriented or
// self-intersecting. repairSurface fixes what it can with CGAL's Polygon Mesh Processing
// and reports every change; InputComplex::build then validates the result as usual.
#pragma once

#include "isotet/InputComplex.h"

#include <optional>
#include <string>

namespace isotet {

struct RepairOptions
{
  /// Vertices closer than this (input units) are merged; <= 0: 1e-6 of the bbox diagonal.
  double tolerance = 0;
  /// Holes bounded by at most this many edges are filled; a larger one is an InputError.
  int maxHoleEdges = 20;
  /// Set: the sharp edges of the result are detected at this dihedral angle (degrees),
  /// as for an input without tagged sharp edges. Unset: the given sharp edges are carried
  /// over where both endpoints survive (split where a self-intersection is resolved).
  std::optional<double> featureAngle;
  /// Resolve self-intersections. CGAL 5.5's autorefinement, which this step uses, crashes
  /// (SIGSEGV) on some inputs fuzzing found (testing/fuzz/autorefine-crashes): the fuzz
  /// target turns it off.
  bool resolveSelfIntersections = true;
  /// Internal: the pass after the self-intersection step (merges its rounding duplicates).
  bool secondPass = false;
};

/// What the repair changed, in the order the steps run.
struct RepairReport
{
  bool ran = false;            ///< false: the input is not a triangle soup the repair can read
  int verticesMerged = 0;      ///< vertices merged into a vertex closer than the tolerance
  int degenerateTrianglesRemoved = 0; ///< repeated vertices after merging, or zero area
  int duplicateTrianglesRemoved = 0;
  int trianglesReoriented = 0; ///< triangles whose orientation the repair reversed
  int verticesSplit = 0;       ///< duplicated to separate sheets touching at a non-manifold vertex or edge
  int bordersStitched = 0;     ///< pairs of coincident border edges joined
  int holesFilled = 0;
  int holeTrianglesAdded = 0;
  int intersectionsResolved = 0; ///< pairs of intersecting triangles before the repair, when all were resolved
  int intersectionsLeft = 0;     ///< pairs still intersecting (InputComplex::build reports them)
  int sharpEdgesDropped = 0;     ///< given sharp edges that could not be carried over
  int featureVerticesDropped = 0;
  double toleranceUsed = 0;
  int trianglesBefore = 0;
  int trianglesAfter = 0;

  /// Whether any step changed the surface.
  bool changed() const;
  /// One line listing the non-zero counts, for the single warning the front ends print.
  std::string summary() const;
};

/// Repairs `surface` in place (callers pass a copy of their input). Steps, in order:
/// merge vertices closer than the tolerance; remove degenerate and duplicated triangles;
/// orient each connected sheet consistently (keeping the orientation most of its
/// triangles had) and outermost closed sheets outward; stitch coincident borders; fill
/// holes of at most maxHoleEdges edges; resolve self-intersections (autorefinement, then
/// CGAL's local remeshing when that fails). When nothing needed repair, `surface` is left
/// exactly as it was. Throws InputError (open surface) for a hole larger than
/// maxHoleEdges (the surface is then left as it was), and std::runtime_error when a CGAL
/// step fails on a configuration it does not handle (likewise). A surface that is still
/// invalid afterwards is returned as it is: InputComplex::build names the check that
/// fails. (Zero-area triangles are removed on the oriented mesh, where an edge flip can
/// remove them without opening a hole.)
RepairReport repairSurface(SurfaceInput& surface, const RepairOptions& options = {});

/// The hint ending every error about a problem repairSurface can fix, when it is off.
constexpr const char* RepairHint = "turn on Repair Input (isotet-mesh --repair) to let IsoTet fix this";

/// Whether repairSurface addresses errors of this kind.
bool isRepairable(InputErrorKind kind);

} // namespace isotet
