// CGAL's make_mesh_3, the peer IsoTet is measured against, at the criteria mapping the
// benchmarks state: never part of the product. Header-only, included by the bench
// programs (each is its own translation unit).
#pragma once

#include "MeshQualityRoutine.h"
#include "isotet/InputComplex.h"

#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polyhedral_mesh_domain_with_features_3.h>
#include <CGAL/Random.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/make_mesh_3.h>

#include <cmath>
#include <map>

namespace isotet::bench {

enum class CgalStages
{
  Refine,
  Odt,
  OdtPerturbExude,
};

struct CgalSettings
{
  double size = 0;          ///< L: edge_size, and facet_size and cell_size (see matchedRadii)
  double approximation = 0; ///< facet_distance
  double ratio = 2;         ///< cell_radius_edge_ratio; facet_angle = asin(1 / (2 ratio))
  double featureAngle = 60; ///< detect_features
  /// false: facet_size = cell_size = L (CGAL bounds circumradii); true: the circumradius
  /// of an equilateral triangle (L / sqrt 3) and of a regular tet (L sqrt 6 / 4) of edge L.
  bool matchedRadii = false;
  CgalStages stages = CgalStages::Refine;
  double timeLimit = 0; ///< seconds for each of ODT, perturbation, exudation; 0: none
  unsigned seed = 0;
};

/// CGAL's facet_angle bounds the smallest angle; a radius-edge ratio s allows down to asin(1 / (2 s)).
inline double facetAngleFor(double ratio) { return std::asin(1.0 / (2.0 * ratio)) * 180.0 / std::acos(-1.0); }

/// The tets in CGAL's complex (feature detection and meshing both run here).
inline PlainMesh runMakeMesh3(const SurfaceInput& surface, const CgalSettings& s)
{
  using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
  using Domain = CGAL::Polyhedral_mesh_domain_with_features_3<Kernel, SurfaceMesh>;
  using Tr = CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type;
  using C3t3 = CGAL::Mesh_complex_3_in_triangulation_3<Tr, Domain::Corner_index, Domain::Curve_index>;
  using MeshCriteria = CGAL::Mesh_criteria_3<Tr>;
  namespace params = CGAL::parameters;

  CGAL::get_default_random() = CGAL::Random(s.seed);
  SurfaceMesh sm;
  std::vector<SurfaceMesh::Vertex_index> v;
  for (const auto& p : surface.points)
    v.push_back(sm.add_vertex(Kernel::Point_3(p[0], p[1], p[2])));
  for (const auto& f : surface.faces)
    sm.add_face(v[f[0]], v[f[1]], v[f[2]]);
  Domain domain(sm);
  domain.detect_features(s.featureAngle);
  const double facetSize = s.matchedRadii ? s.size / std::sqrt(3.0) : s.size;
  const double cellSize = s.matchedRadii ? s.size * std::sqrt(6.0) / 4 : s.size;
  MeshCriteria criteria(params::edge_size = s.size, params::facet_angle = facetAngleFor(s.ratio),
                        params::facet_size = facetSize, params::facet_distance = s.approximation,
                        params::cell_radius_edge_ratio = s.ratio, params::cell_size = cellSize);
  const double limit = s.timeLimit;
  const C3t3 c3t3 = [&] {
    if (s.stages == CgalStages::Refine)
      return CGAL::make_mesh_3<C3t3>(domain, criteria, params::no_perturb(), params::no_exude());
    if (s.stages == CgalStages::Odt)
      return CGAL::make_mesh_3<C3t3>(domain, criteria, params::odt(params::time_limit = limit), params::no_perturb(),
                                     params::no_exude());
    return CGAL::make_mesh_3<C3t3>(domain, criteria, params::odt(params::time_limit = limit),
                                   params::perturb(params::time_limit = limit),
                                   params::exude(params::time_limit = limit));
  }();

  PlainMesh m;
  std::map<Tr::Vertex_handle, int> index;
  const Tr& tr = c3t3.triangulation();
  auto indexOf = [&](const Tr::Vertex_handle& vh) {
    const auto it = index.find(vh);
    if (it != index.end())
      return it->second;
    const auto& p = tr.point(vh).point();
    m.points.push_back({p.x(), p.y(), p.z()});
    return index[vh] = static_cast<int>(m.points.size()) - 1;
  };
  for (auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c)
    m.tets.push_back({indexOf(c->vertex(0)), indexOf(c->vertex(1)), indexOf(c->vertex(2)), indexOf(c->vertex(3))});
  return m;
}

} // namespace isotet::bench
