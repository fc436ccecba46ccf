#include "SizingField.h"

#include <queue>
#include <unordered_map>
#include <utility>
#include <vector>

namespace isotet::detail {

void SizingField::update(const Delaunay& tr, const ResolvedCriteria& criteria)
{
  // Dense per-vertex arrays by id; adjacency along the edges of restricted tets.
  int idCount = 0;
  for (auto v = tr.finite_vertices_begin(); v != tr.finite_vertices_end(); ++v)
    idCount = std::max(idCount, v->info().id + 1);
  std::vector<double> lengthSum(idCount, 0.0);
  std::vector<int> lengthCount(idCount, 0);
  std::vector<VertexHandle> byId(idCount);
  // Adjacency in one array (CSR), counted in a first scan: built every batch, a vector
  // per vertex cost more in allocations than the rest of this function. Each vertex's
  // neighbours keep the order of the scan (an edge once per restricted tet).
  std::vector<size_t> firstNeighbour(idCount + 1, 0);
  for (auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c)
    if (isMeshTet(c))
      for (int i = 0; i < 4; ++i)
        firstNeighbour[c->vertex(i)->info().id + 1] += 3;
  for (int id = 0; id < idCount; ++id)
    firstNeighbour[id + 1] += firstNeighbour[id];
  std::vector<int> neighbours(firstNeighbour[idCount]);
  std::vector<size_t> filled(firstNeighbour.begin(), firstNeighbour.end() - 1);
  for (auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c)
  {
    if (!isMeshTet(c))
      continue;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
      {
        const VertexHandle a = c->vertex(i), b = c->vertex(j);
        const double l = distance(toVec(a->point()), toVec(b->point()));
        for (VertexHandle x : {a, b})
        {
          lengthSum[x->info().id] += l;
          ++lengthCount[x->info().id];
          byId[x->info().id] = x;
        }
        neighbours[filled[a->info().id]++] = b->info().id;
        neighbours[filled[b->info().id]++] = a->info().id;
      }
  }

  // An edge is listed once per restricted tet through it (about five times): its later
  // listings could only offer the same bound again, so each vertex keeps the first.
  std::vector<size_t> uniqueEnd(idCount);
  std::vector<int> seenFrom(idCount, -1);
  for (int id = 0; id < idCount; ++id)
  {
    size_t end = firstNeighbour[id];
    for (size_t k = firstNeighbour[id]; k < filled[id]; ++k)
    {
      const int n = neighbours[k];
      if (seenFrom[n] == id)
        continue;
      seenFrom[n] = id;
      neighbours[end++] = n;
    }
    uniqueEnd[id] = end;
  }

  std::vector<double> s(idCount, 0.0);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  for (auto v = tr.finite_vertices_begin(); v != tr.finite_vertices_end(); ++v)
  {
    const int id = v->info().id;
    const double user = criteria.sizeAt(toVec(v->point()));
    s[id] = lengthCount[id] > 0 ? std::min(user, lengthSum[id] / lengthCount[id]) : user;
    if (lengthCount[id] > 0)
      queue.push({s[id], id});
  }
  // Dijkstra: once the smallest value is final, it bounds its neighbours.
  while (!queue.empty())
  {
    const auto [value, id] = queue.top();
    queue.pop();
    if (value > s[id])
      continue;
    const Vec3 p = toVec(byId[id]->point());
    for (size_t k = firstNeighbour[id]; k < uniqueEnd[id]; ++k)
    {
      const int n = neighbours[k];
      const double bound = value + K * distance(p, toVec(byId[n]->point()));
      if (bound < s[n])
      {
        s[n] = bound;
        queue.push({bound, n});
      }
    }
  }
  for (auto v = tr.finite_vertices_begin(); v != tr.finite_vertices_end(); ++v)
    v->info().sizing = s[v->info().id];
}

} // namespace isotet::detail
