// isotet-quality: the benchmarks' one quality routine (MeshQualityRoutine.h) on a mesh
// file, whichever mesher wrote it: IsoTet's .vtu, MEDIT .mesh (CGAL, Gmsh), TetGen's
// PREFIX.node/.ele. Prints one line of "name value" pairs for the comparison script.
//
//   isotet-quality MESH [--surface IN.off] [--size L] [--write-vtu OUT.vtu] [--delaunay]
//
// --surface: the input, for the Hausdorff distance (else not measured) and the diagonal;
// --size: L for the edge figures (default 1); --write-vtu: the tets with their
// MinDihedralAngle for pictures; --delaunay: also times CGAL's plain Delaunay
// triangulation of the mesh's points (spatially sorted insertion), the physical limit
// of any Delaunay mesher on that point set.
#include "MeshFiles.h"
#include "isotet/SurfaceIO.h"

#include <CGAL/Delaunay_triangulation_3.h>

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLUnstructuredGridReader.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

using isotet::bench::PlainMesh;

bool endsWith(const std::string& s, const std::string& tail)
{
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

PlainMesh readVtu(const std::string& path)
{
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  if (!reader->CanReadFile(path.c_str()))
    throw isotet::bench::fileError(path, "not a readable .vtu file");
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkUnstructuredGrid* grid = reader->GetOutput();
  PlainMesh m;
  for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i)
  {
    double p[3];
    grid->GetPoint(i, p);
    m.points.push_back({p[0], p[1], p[2]});
  }
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    if (grid->GetCellType(c) != VTK_TETRA)
      throw isotet::bench::fileError(path, "cell " + std::to_string(c) + " is not a tetrahedron");
    vtkIdType n;
    const vtkIdType* ids;
    grid->GetCellPoints(c, n, ids);
    m.tets.push_back({static_cast<int>(ids[0]), static_cast<int>(ids[1]), static_cast<int>(ids[2]),
                      static_cast<int>(ids[3])});
  }
  return m;
}

PlainMesh readMesh(const std::string& path)
{
  PlainMesh m;
  if (endsWith(path, ".vtu"))
    m = readVtu(path);
  else if (endsWith(path, ".mesh"))
    m = isotet::bench::readMedit(path);
  else if (endsWith(path, ".ele") || endsWith(path, ".node"))
    m = isotet::bench::readTetgen(path.substr(0, path.find_last_of('.')));
  else
    throw isotet::bench::fileError(path, "unknown extension (use .vtu, .mesh, .node or .ele)");
  isotet::bench::requireTets(m, path);
  return m;
}

void writeVtu(const PlainMesh& m, const std::string& path)
{
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const auto& p : m.points)
    points->InsertNextPoint(p[0], p[1], p[2]);
  grid->SetPoints(points);
  vtkNew<vtkDoubleArray> angles;
  angles->SetName("MinDihedralAngle");
  grid->Allocate(static_cast<vtkIdType>(m.tets.size()));
  for (const auto& t : m.tets)
  {
    const vtkIdType ids[4] = {t[0], t[1], t[2], t[3]};
    grid->InsertNextCell(VTK_TETRA, 4, ids);
    angles->InsertNextValue(
        isotet::dihedralAngleRange(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]])[0]);
  }
  grid->GetCellData()->AddArray(angles);
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetInputData(grid);
  writer->SetFileName(path.c_str());
  writer->SetDataModeToBinary(); // Debian's ParaView 5.11 cannot read appended data back
  if (!writer->Write())
    throw std::runtime_error("cannot write " + path);
}

double delaunaySeconds(const PlainMesh& m)
{
  using Kernel = isotet::bench::Kernel;
  std::vector<Kernel::Point_3> points;
  points.reserve(m.points.size());
  for (const auto& p : m.points)
    points.emplace_back(p[0], p[1], p[2]);
  const auto start = std::chrono::steady_clock::now();
  CGAL::Delaunay_triangulation_3<Kernel> tr(points.begin(), points.end());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return tr.number_of_vertices() > 0 ? seconds : 0.0;
}

const char* const Usage = "usage: isotet-quality MESH [--surface IN.off] [--size L] [--write-vtu OUT.vtu] [--delaunay]\n";

} // namespace

int main(int argc, char** argv)
{
  std::string meshPath, surfacePath, vtuPath;
  double size = 1;
  bool delaunay = false;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    const bool hasValue = i + 1 < argc;
    if (a == "--surface" && hasValue)
      surfacePath = argv[++i];
    else if (a == "--size" && hasValue)
      size = std::atof(argv[++i]);
    else if (a == "--write-vtu" && hasValue)
      vtuPath = argv[++i];
    else if (a == "--delaunay")
      delaunay = true;
    else if (a.rfind("--", 0) == 0 || !meshPath.empty())
    {
      std::fprintf(stderr, "error: unexpected '%s'\n%s", a.c_str(), Usage);
      return 1;
    }
    else
      meshPath = a;
  }
  if (meshPath.empty() || !(size > 0))
  {
    std::fprintf(stderr, "%s", Usage);
    return 1;
  }
  try
  {
    const PlainMesh m = readMesh(meshPath);
    std::vector<isotet::bench::Kernel::Triangle_3> input;
    double diagonal = 1;
    if (!surfacePath.empty())
    {
      const isotet::SurfaceInput s = isotet::readSurfaceFile(surfacePath);
      input = isotet::bench::inputTriangles(s);
      diagonal = isotet::bench::boundingDiagonal(s.points);
    }
    const isotet::bench::QualityFigures q = isotet::bench::measureQuality(m, input, diagonal, size);
    std::printf("vertices %ld tets %ld inverted %ld min_dihedral %.2f max_dihedral %.2f lt10 %ld lt15 %ld "
                "hausdorff %.5f p99_edge/L %.3f max_edge/L %.3f boundary %ld",
                q.vertices, q.tets, q.inverted, q.minDihedral, q.maxDihedral, q.under10, q.under15,
                input.empty() ? -1.0 : q.hausdorff, q.p99EdgeOverL, q.maxEdgeOverL, q.boundaryTriangles);
    if (delaunay)
      std::printf(" delaunay_seconds %.3f", delaunaySeconds(m));
    std::printf("\n");
    if (!vtuPath.empty())
      writeVtu(m, vtuPath);
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
