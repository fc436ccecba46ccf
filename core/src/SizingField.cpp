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
  std::vector<std::vector<int>> neighbours(idCount);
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
        neighbours[a->info().id].push_back(b->info().id);
        neighbours[b->info().id].push_back(a->info().id);
      }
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
    for (int n : neighbours[id])
    {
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
