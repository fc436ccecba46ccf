#include "RefinementCriteria.h"

#include "isotet/InputComplex.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace isotet::detail {

namespace {
double fieldOr(const ScalarField& field, double constant, const Vec3& p)
{
  if (field)
  {
    const double v = field(p);
    if (v > 0 && std::isfinite(v))
      return v;
  }
  return constant;
}

void requireFinite(double v, const char* name)
{
  if (!std::isfinite(v))
    throw std::runtime_error(std::string("criterion ") + name + " is not a finite number");
}
} // namespace

double ResolvedCriteria::sizeAt(const Vec3& p) const { return scale * fieldOr(sizeField, sizeConstant, p); }

double ResolvedCriteria::approximationAt(const Vec3& p) const
{
  return scale * fieldOr(approximationField, approximationConstant, p);
}

ResolvedCriteria ResolvedCriteria::relaxed(double factor) const
{
  ResolvedCriteria r = *this;
  r.scale = scale * factor;
  return r;
}

ResolvedCriteria resolveCriteria(const Criteria& c, const InputComplex& complex)
{
  const double diagonal = complex.bounds().diagonal();
  if (!(diagonal > 0) || !std::isfinite(diagonal))
    throw std::runtime_error("the input surface has a degenerate bounding box");
  requireFinite(c.maxEdgeLength, "maxEdgeLength");
  requireFinite(c.approximationError, "approximationError");
  requireFinite(c.facetShapeBound, "facetShapeBound");
  requireFinite(c.tetShapeBound, "tetShapeBound");

  ResolvedCriteria r;
  r.sizeConstant = c.maxEdgeLength > 0 ? c.maxEdgeLength : 0.05 * diagonal;
  r.sizeField = c.sizingField;
  r.approximationConstant = c.approximationError > 0 ? c.approximationError : 0.002 * diagonal;
  r.approximationField = c.approximationField;
  r.facetShapeBound = c.facetShapeBound;
  r.tetShapeBound = c.tetShapeBound;
  r.preserveTopology = c.preserveTopology;
  r.manifoldBoundary = c.manifoldBoundary;
  return r;
}

} // namespace isotet::detail
