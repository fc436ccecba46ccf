// The input piecewise smooth complex (paper 2.1): a closed triangle surface, its sharp
// edges chained into creases, feature vertices (corners, darts, tips, cusps), surface
// patches bounded by creases, and the nesting of closed components into sub-domains.
#pragma once

#include "isotet/Geometry.h"
#include "isotet/InputError.h"

#include <array>
#include <string>
#include <vector>

namespace isotet {

/// What a caller hands to the core: a triangle soup with tagged sharp edges.
struct SurfaceInput
{
  std::vector<Vec3> points;
  std::vector<std::vector<int>> faces;       ///< each must be a triangle
  std::vector<std::array<int, 2>> sharpEdges; ///< vertex pairs; each must be a surface edge
  std::vector<int> userFeatureVertices;       ///< tips and cusps, which valence cannot reveal
  std::vector<int> patchIds;                  ///< optional, one per face; empty: derived from creases
};

enum class FeatureKind
{
  Corner, ///< three or more sharp edges
  Dart,   ///< one sharp edge
  Tip,    ///< no sharp edge, given by the user
  Cusp,   ///< two sharp edges, given by the user
};
const char* toString(FeatureKind kind);

struct FeatureVertex
{
  int vertex;
  FeatureKind kind;
};

/// A chain of sharp edges. Open creases run between two feature vertices (front and
/// back); a closed crease is a cycle whose last vertex connects back to its first.
struct Crease
{
  std::vector<int> vertices;
  bool closed = false;
  int segmentCount() const { return static_cast<int>(vertices.size()) - (closed ? 0 : 1); }
  std::array<int, 2> segment(int i) const
  {
    return {vertices[i], vertices[(i + 1) % vertices.size()]};
  }
};

struct SharpEdge
{
  std::array<int, 2> vertices;
  int crease;
};

/// One closed, connected sheet of the surface and where it sits among the others.
struct SurfaceComponent
{
  std::vector<int> triangles;
  double enclosedVolume = 0; ///< positive: the stored orientation faces outward
  int parent = -1;           ///< the smallest component that encloses this one, -1 if none
  int depth = 0;             ///< number of components that enclose this one
  bool boundsCavity = false; ///< inward-facing inner sheet: the region inside is void
  int insideSubdomain = 0;   ///< sub-domain id just inside the sheet, 0 when void
};

/// Vertex classification used by the topology criterion (paper 2.4).
enum class VertexLocation
{
  Feature,
  Crease,
  Surface,
};

/// Surface edges whose two adjacent triangles' normals differ by more than angleDegrees.
/// The fallback when the caller tags no sharp edges; non-triangles, bad indices and
/// edges without exactly two faces are skipped (InputComplex::build reports them).
std::vector<std::array<int, 2>> detectSharpEdges(const std::vector<Vec3>& points,
                                                 const std::vector<std::vector<int>>& faces,
                                                 double angleDegrees);

/// A similarity x' = (x - origin) / scale: the mesher works in a canonical frame so that
/// the result does not depend on the input's units or distance from the origin.
struct Similarity
{
  Vec3 origin{0, 0, 0};
  double scale = 1;
  // Divides rather than multiplying by 1 / scale: points at simple fractions of the
  // extent then map to the same doubles whatever the units.
  Vec3 toLocal(const Vec3& x) const
  {
    return {(x[0] - origin[0]) / scale, (x[1] - origin[1]) / scale, (x[2] - origin[2]) / scale};
  }
  Vec3 toWorld(const Vec3& x) const { return origin + scale * x; }
};

class InputComplex
{
public:
  /// Validates and analyses. Throws InputError naming the first offending element.
  static InputComplex build(const SurfaceInput& input);

  const std::vector<Vec3>& points() const { return Points; }
  const std::vector<std::array<int, 3>>& triangles() const { return Triangles; }
  /// Patch index per triangle, dense in [0, patchCount()).
  const std::vector<int>& trianglePatches() const { return TrianglePatch; }
  int patchCount() const { return PatchCount; }
  const std::vector<Crease>& creases() const { return Creases; }
  const std::vector<SharpEdge>& sharpEdges() const { return SharpEdges; }
  const std::vector<FeatureVertex>& featureVertices() const { return Features; }
  const std::vector<SurfaceComponent>& components() const { return Components; }
  /// Number of meshed sub-domains; ids run from 1 to subdomainCount(), 0 is outside/void.
  int subdomainCount() const { return SubdomainCount; }
  const Box3& bounds() const { return Bounds; }

  VertexLocation vertexLocation(int vertex) const { return VertexLocations[vertex]; }
  /// Crease index of a crease vertex, -1 otherwise.
  int vertexCrease(int vertex) const { return VertexCrease[vertex]; }
  /// Index into featureVertices() of a feature vertex, -1 otherwise.
  int vertexFeature(int vertex) const { return VertexFeature[vertex]; }

  /// The frame that centres the bounding box and scales its largest extent to 1.
  Similarity canonicalFrame() const;
  /// A copy with every point mapped by frame.toLocal (bounds and volumes follow).
  InputComplex inFrame(const Similarity& frame) const;

  /// Non-fatal remarks made during analysis (e.g. "component 0 was inward and was flipped").
  const std::vector<std::string>& warnings() const { return Warnings; }

private:
  friend class InputComplexBuilder;
  std::vector<Vec3> Points;
  std::vector<std::array<int, 3>> Triangles;
  std::vector<int> TrianglePatch;
  int PatchCount = 0;
  std::vector<Crease> Creases;
  std::vector<SharpEdge> SharpEdges;
  std::vector<FeatureVertex> Features;
  std::vector<SurfaceComponent> Components;
  int SubdomainCount = 0;
  Box3 Bounds;
  std::vector<VertexLocation> VertexLocations;
  std::vector<int> VertexCrease;
  std::vector<int> VertexFeature;
  std::vector<std::string> Warnings;
};

} // namespace isotet
