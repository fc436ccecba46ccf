// Which patches and creases a mesh vertex belongs to, for the topology criterion of
// paper 2.4: a surface vertex belongs to its patch; a crease vertex to its crease and
// the patches on either side; a feature vertex to every incident crease and patch.
#pragma once

#include "MesherVertexKind.h"

#include <vector>

namespace isotet {

class InputComplex;

namespace detail {

class PscMembership
{
public:
  explicit PscMembership(const InputComplex& complex);

  /// Sorted patch indices; empty for interior and far vertices.
  const std::vector<int>& patchesOf(VertexKind kind, int index) const;
  /// Sorted crease indices; empty unless a feature or crease vertex.
  const std::vector<int>& creasesOf(VertexKind kind, int index) const;

  /// True when every list contains `value`.
  static bool allContain(const std::vector<const std::vector<int>*>& lists, int value);
  /// True when the lists share at least one value.
  static bool shareValue(const std::vector<const std::vector<int>*>& lists);

private:
  std::vector<std::vector<int>> PatchesOfFeature, CreasesOfFeature;
  std::vector<std::vector<int>> PatchesOfCrease, CreaseItself;
  std::vector<std::vector<int>> PatchItself;
  std::vector<int> None;
};

} // namespace detail
} // namespace isotet
