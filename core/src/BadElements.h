// Bad restricted elements (paper 2.4): size, approximation, shape and topology tests
// on restricted edges, facets and tets, and the topological disk condition at surface
// and crease vertices. Each bad element comes with its Steiner point (before the
// encroachment rules of the independent-set construction alter it).
#pragma once

#include "MesherTriangulation.h"
#include "PscMembership.h"
#include "RefinementCriteria.h"

#include <vector>

namespace isotet::detail {

class RestrictedDelaunay;

/// Scores above 1 violate a criterion; larger is worse. The combinatorial criteria get
/// fixed scores above any geometric ratio that occurs in practice, so they go first.
namespace score {
constexpr double DiskCondition = 3e6;
constexpr double Topology = 2e6;
constexpr double SideConsistency = 1e6;
} // namespace score

struct SteinerCandidate
{
  double score = 0;
  Point point;
  VertexKind kind = VertexKind::Interior; ///< where the point lies: crease, surface, interior
  int index = -1;                         ///< its crease or patch
  double radius = 0;                      ///< radius of the primitive's empty (restricted Delaunay) ball
  CellHandle hint;                        ///< a cell near the point, to start locating
  int facet = -1;                         ///< for a facet's point: the facet is (hint, facet)
  int order = 0;                          ///< generation order: deterministic tie break
};

struct BadTet
{
  CellHandle cell;
  double score;
};

struct BadElements
{
  std::vector<SteinerCandidate> edges;  ///< restricted crease edges, worst first
  std::vector<SteinerCandidate> facets; ///< restricted facets, worst first
  std::vector<BadTet> tets;             ///< restricted tets, in cell order
  size_t count() const { return edges.size() + facets.size() + tets.size(); }
  bool empty() const { return count() == 0; }
};

/// Scans the restricted triangulation (RestrictedDelaunay::update() must be current).
/// A non-zero `cacheToken` names the criteria: the geometric badness of each restricted
/// tet is then computed once, stored with it, and reused by later scans with the same
/// token until the tet is recomputed. The caller keeps one token per
/// criteria (0: compute everything afresh, cache untouched).
BadElements findBadElements(const RestrictedDelaunay& rdt, const ResolvedCriteria& criteria,
                            const PscMembership& membership, unsigned cacheToken = 0);

/// Geometric badness of a restricted tet (size, shape); <= 1 when it meets the criteria.
double tetBadness(const CellHandle& c, const ResolvedCriteria& criteria);
/// Geometric badness of restricted facet (c, i) (size, approximation, shape); its
/// approximation error (circumcenter to surface point) goes to `error` if given.
double facetBadness(const RestrictedDelaunay& rdt, const CellHandle& c, int i, const ResolvedCriteria& criteria,
                    double* error = nullptr);

} // namespace isotet::detail
