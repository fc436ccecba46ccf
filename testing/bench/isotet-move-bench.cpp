// isotet-move-bench [cgal|ours|both] [MOVES]: the cost of one vertex move, IsoTet's
// relocateVertex against CGAL's move_if_no_collision, side by side in one process.
// Both move the same vertices of two identical Delaunay triangulations (20,000 random
// points in a cube, far corners around them) by the same short random steps, about a
// quarter of the spacing, as the optimizer does. Prints seconds, new cells and whether
// the triangulation is valid; with one mesher only (for callgrind), its figures alone.
#include "../../core/src/VertexRelocation.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

using namespace isotet::detail;

namespace {

struct Result
{
  double seconds = 0;
  size_t cells = 0;
  bool valid = false;
};

Result run(bool ours, int moves)
{
  std::mt19937 random(3);
  std::uniform_real_distribution<double> unit(-1, 1);
  Delaunay tr;
  for (int i = 0; i < 8; ++i)
    tr.insert(Point(i & 1 ? 10 : -10, i & 2 ? 10 : -10, i & 4 ? 10 : -10));
  std::vector<VertexHandle> vertices;
  for (int i = 0; i < 20000; ++i)
  {
    const VertexHandle v = tr.insert(Point(unit(random), unit(random), unit(random)));
    v->info().id = i;
    vertices.push_back(v);
  }
  std::normal_distribution<double> step(0, 0.02);
  std::uniform_int_distribution<size_t> pick(0, vertices.size() - 1);
  std::vector<CellHandle> fresh;
  Result r;
  const auto start = std::chrono::steady_clock::now();
  for (int m = 0; m < moves; ++m)
  {
    const VertexHandle v = vertices[pick(random)];
    const Point& x = v->point();
    const Point p(x.x() + step(random), x.y() + step(random), x.z() + step(random));
    fresh.clear();
    if (ours)
      relocateVertex(tr, v, p, fresh);
    else if (tr.move_if_no_collision_and_give_new_cells(v, p, std::back_inserter(fresh)) != v)
      fresh.clear();
    r.cells += fresh.size();
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.valid = tr.is_valid();
  return r;
}

void print(const char* name, const Result& r)
{
  std::printf("%-5s %.3f s, %zu new cells, valid %s\n", name, r.seconds, r.cells, r.valid ? "yes" : "NO");
}

} // namespace

int main(int argc, char** argv)
{
  const std::string which = argc > 1 ? argv[1] : "both";
  const int moves = argc > 2 ? std::atoi(argv[2]) : 200000;
  if (which != "cgal" && which != "ours" && which != "both")
  {
    std::fprintf(stderr, "usage: isotet-move-bench [cgal|ours|both] [MOVES]\n");
    return 2;
  }
  Result cgal, ours;
  if (which != "ours")
    print("cgal", cgal = run(false, moves));
  if (which != "cgal")
    print("ours", ours = run(true, moves));
  if (which == "both")
    std::printf("ours / cgal: %.2f (time), same new cells: %s\n", ours.seconds / cgal.seconds,
                ours.cells == cgal.cells ? "yes" : "NO");
  const bool valid = (which == "ours" || cgal.valid) && (which == "cgal" || ours.valid);
  return valid ? 0 : 1;
}
