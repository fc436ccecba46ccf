// Tetrahedral meshes as the peers write them, read into the quality routine's PlainMesh:
// MEDIT .mesh (CGAL, Gmsh), TetGen .node/.ele, and VTK .vtu (IsoTet) in isotet-quality.
// Every reader throws std::runtime_error naming the file and what is wrong with it.
#pragma once

#include "MeshQualityRoutine.h"

#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>

namespace isotet::bench {

inline std::runtime_error fileError(const std::string& path, const std::string& what)
{
  return std::runtime_error("cannot read " + path + ": " + what);
}

/// MEDIT: keyword sections (Vertices, Tetrahedra, ...) each followed by a count and its
/// rows; indices are 1-based. Sections other than vertices and tets are skipped.
inline PlainMesh readMedit(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
    throw fileError(path, "no such file");
  // Numbers per row of the sections a writer may add (MEDIT's specification).
  const std::map<std::string, int> widths = {
      {"Vertices", 4},  {"Edges", 3},           {"Triangles", 4}, {"Quadrilaterals", 5},
      {"Tetrahedra", 5}, {"Hexahedra", 9},       {"Corners", 1},   {"RequiredVertices", 1},
      {"Ridges", 1},     {"RequiredEdges", 1},   {"Normals", 3},   {"NormalAtVertices", 2},
      {"Tangents", 3},   {"TangentAtVertices", 2}, {"Prisms", 7}};
  PlainMesh m;
  std::string word;
  while (in >> word)
  {
    if (word == "End")
      break;
    if (word == "MeshVersionFormatted" || word == "Dimension")
    {
      in >> word;
      continue;
    }
    if (!word.empty() && word[0] == '#')
    {
      std::getline(in, word);
      continue;
    }
    const auto width = widths.find(word);
    if (width == widths.end())
      throw fileError(path, "unknown MEDIT section '" + word + "'");
    long count = -1;
    if (!(in >> count) || count < 0)
      throw fileError(path, "no count after " + word);
    for (long i = 0; i < count; ++i)
    {
      std::vector<double> row(width->second);
      for (double& x : row)
        if (!(in >> x))
          throw fileError(path, "truncated section " + word);
      if (word == "Vertices")
        m.points.push_back({row[0], row[1], row[2]});
      else if (word == "Tetrahedra")
        m.tets.push_back({static_cast<int>(row[0]) - 1, static_cast<int>(row[1]) - 1, static_cast<int>(row[2]) - 1,
                          static_cast<int>(row[3]) - 1});
    }
  }
  return m;
}

/// TetGen: PREFIX.node ("n 3 attributes markers", then "i x y z ...") and PREFIX.ele
/// ("m 4 attributes", then "i a b c d ..."); numbering from 0 or 1, as the file says.
inline PlainMesh readTetgen(const std::string& prefix)
{
  auto lines = [](std::ifstream& in) {
    std::vector<std::string> out;
    std::string line;
    while (std::getline(in, line))
    {
      const size_t hash = line.find('#');
      if (hash != std::string::npos)
        line.erase(hash);
      if (line.find_first_not_of(" \t\r") != std::string::npos)
        out.push_back(line);
    }
    return out;
  };
  const std::string nodePath = prefix + ".node", elePath = prefix + ".ele";
  std::ifstream nodes(nodePath), eles(elePath);
  if (!nodes)
    throw fileError(nodePath, "no such file");
  if (!eles)
    throw fileError(elePath, "no such file");
  PlainMesh m;
  std::map<long, int> indexOf;
  const auto nodeLines = lines(nodes);
  long n = 0;
  if (nodeLines.empty() || !(std::istringstream(nodeLines[0]) >> n) || n < 0 ||
      static_cast<long>(nodeLines.size()) < n + 1)
    throw fileError(nodePath, "bad header or too few nodes");
  for (long i = 1; i <= n; ++i)
  {
    std::istringstream row(nodeLines[i]);
    long id;
    Vec3 p;
    if (!(row >> id >> p[0] >> p[1] >> p[2]))
      throw fileError(nodePath, "bad node line " + std::to_string(i));
    indexOf[id] = static_cast<int>(m.points.size());
    m.points.push_back(p);
  }
  const auto eleLines = lines(eles);
  long t = 0;
  int corners = 0;
  if (eleLines.empty() || !(std::istringstream(eleLines[0]) >> t >> corners) || t < 0 ||
      static_cast<long>(eleLines.size()) < t + 1)
    throw fileError(elePath, "bad header or too few tets");
  if (corners != 4)
    throw fileError(elePath, "tets with " + std::to_string(corners) + " nodes (only linear tets are measured)");
  for (long i = 1; i <= t; ++i)
  {
    std::istringstream row(eleLines[i]);
    long id, v[4];
    if (!(row >> id >> v[0] >> v[1] >> v[2] >> v[3]))
      throw fileError(elePath, "bad tet line " + std::to_string(i));
    std::array<int, 4> tet;
    for (int k = 0; k < 4; ++k)
    {
      const auto it = indexOf.find(v[k]);
      if (it == indexOf.end())
        throw fileError(elePath, "tet " + std::to_string(id) + " names an unknown node");
      tet[k] = it->second;
    }
    m.tets.push_back(tet);
  }
  return m;
}

/// Checks what every reader must give: tets whose indices are points of the file.
inline void requireTets(const PlainMesh& m, const std::string& path)
{
  if (m.tets.empty())
    throw fileError(path, "no tetrahedra");
  const int n = static_cast<int>(m.points.size());
  for (const auto& t : m.tets)
    for (int v : t)
      if (v < 0 || v >= n)
        throw fileError(path, "a tet names point " + std::to_string(v + 1) + " of " + std::to_string(n));
}

/// MEDIT output, 1-based, every reference 1.
inline void writeMedit(const PlainMesh& m, const std::string& path)
{
  std::ofstream out(path);
  if (!out)
    throw std::runtime_error("cannot write " + path);
  out.precision(17);
  out << "MeshVersionFormatted 1\nDimension 3\nVertices\n" << m.points.size() << "\n";
  for (const auto& p : m.points)
    out << p[0] << " " << p[1] << " " << p[2] << " 1\n";
  out << "Tetrahedra\n" << m.tets.size() << "\n";
  for (const auto& t : m.tets)
    out << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << " " << t[3] + 1 << " 1\n";
  out << "End\n";
  if (!out)
    throw std::runtime_error("cannot write " + path);
}

} // namespace isotet::bench
