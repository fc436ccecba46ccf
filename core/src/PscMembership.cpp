#include "PscMembership.h"

#include "MesherVertexKind.h"
#include "isotet/InputComplex.h"

#include <algorithm>
#include <map>
#include <utility>

namespace isotet::detail {

namespace {
void sortUnique(std::vector<int>& v)
{
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}
} // namespace

PscMembership::PscMembership(const InputComplex& complex)
{
  const auto& features = complex.featureVertices();
  const auto& triangles = complex.triangles();
  const auto& patchOf = complex.trianglePatches();
  PatchesOfFeature.resize(features.size());
  CreasesOfFeature.resize(features.size());
  PatchesOfCrease.resize(complex.creases().size());
  CreaseItself.resize(complex.creases().size());
  PatchItself.resize(complex.patchCount());
  for (int p = 0; p < complex.patchCount(); ++p)
    PatchItself[p] = {p};
  for (size_t c = 0; c < CreaseItself.size(); ++c)
    CreaseItself[c] = {static_cast<int>(c)};

  // Patches beside each sharp edge, via the triangles sharing the edge.
  std::map<std::pair<int, int>, std::vector<int>> patchesBesideEdge;
  for (size_t t = 0; t < triangles.size(); ++t)
    for (int k = 0; k < 3; ++k)
    {
      int a = triangles[t][k], b = triangles[t][(k + 1) % 3];
      if (a > b)
        std::swap(a, b);
      patchesBesideEdge[{a, b}].push_back(patchOf[t]);
    }
  for (const SharpEdge& e : complex.sharpEdges())
  {
    const auto key = std::minmax(e.vertices[0], e.vertices[1]);
    auto it = patchesBesideEdge.find({key.first, key.second});
    if (it != patchesBesideEdge.end() && e.crease >= 0)
      PatchesOfCrease[e.crease].insert(PatchesOfCrease[e.crease].end(), it->second.begin(), it->second.end());
    for (int v : e.vertices)
    {
      const int f = complex.vertexFeature(v);
      if (f >= 0 && e.crease >= 0)
        CreasesOfFeature[f].push_back(e.crease);
    }
  }
  for (size_t t = 0; t < triangles.size(); ++t)
    for (int v : triangles[t])
    {
      const int f = complex.vertexFeature(v);
      if (f >= 0)
        PatchesOfFeature[f].push_back(patchOf[t]);
    }
  for (auto* lists : {&PatchesOfFeature, &CreasesOfFeature, &PatchesOfCrease})
    for (auto& l : *lists)
      sortUnique(l);
}

const std::vector<int>& PscMembership::patchesOf(VertexKind kind, int index) const
{
  if (index < 0)
    return None;
  switch (kind)
  {
  case VertexKind::Feature: return index < (int)PatchesOfFeature.size() ? PatchesOfFeature[index] : None;
  case VertexKind::Crease: return index < (int)PatchesOfCrease.size() ? PatchesOfCrease[index] : None;
  case VertexKind::Surface: return index < (int)PatchItself.size() ? PatchItself[index] : None;
  default: return None;
  }
}

const std::vector<int>& PscMembership::creasesOf(VertexKind kind, int index) const
{
  if (index < 0)
    return None;
  switch (kind)
  {
  case VertexKind::Feature: return index < (int)CreasesOfFeature.size() ? CreasesOfFeature[index] : None;
  case VertexKind::Crease: return index < (int)CreaseItself.size() ? CreaseItself[index] : None;
  default: return None;
  }
}

bool PscMembership::allContain(const std::vector<const std::vector<int>*>& lists, int value)
{
  for (const auto* l : lists)
    if (!std::binary_search(l->begin(), l->end(), value))
      return false;
  return true;
}

bool PscMembership::shareValue(const std::vector<const std::vector<int>*>& lists)
{
  if (lists.empty())
    return false;
  for (int v : *lists.front())
    if (allContain(lists, v))
      return true;
  return false;
}

} // namespace isotet::detail
