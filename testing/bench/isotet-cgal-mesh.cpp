// isotet-cgal-mesh: CGAL's make_mesh_3 on an OFF surface, at the criteria mapping of the
// benchmarks (CgalPeer.h), written as MEDIT for the comparison's quality routine. The
// peer, run as a process of its own so that its time and memory are measured like the
// other meshers'.
//
//   isotet-cgal-mesh IN.off OUT.mesh --size L --approx E [--ratio S] [--feature-angle A]
//                    [--stages refine|odt|full] [--matched-radii] [--time-limit T] [--seed N]
#include "CgalPeer.h"
#include "MeshFiles.h"
#include "isotet/SurfaceIO.h"

#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

const char* const Usage =
    "usage: isotet-cgal-mesh IN.off OUT.mesh --size L --approx E [--ratio S] [--feature-angle A]\n"
    "                        [--stages refine|odt|full] [--matched-radii] [--time-limit T] [--seed N]\n"
    "L, E absolute; S radius-edge bound (2); A degrees (60); stages: refine (default), odt, or\n"
    "full = ODT + perturb + exude; --matched-radii: facet_size L/sqrt(3), cell_size L*sqrt(6)/4;\n"
    "T seconds for each optimizer (0: none).\n";

} // namespace

int main(int argc, char** argv)
{
  std::string in, out;
  isotet::bench::CgalSettings settings;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    const bool hasValue = i + 1 < argc;
    auto number = [&] { return std::atof(argv[++i]); };
    if (a == "--size" && hasValue)
      settings.size = number();
    else if (a == "--approx" && hasValue)
      settings.approximation = number();
    else if (a == "--ratio" && hasValue)
      settings.ratio = number();
    else if (a == "--feature-angle" && hasValue)
      settings.featureAngle = number();
    else if (a == "--time-limit" && hasValue)
      settings.timeLimit = number();
    else if (a == "--seed" && hasValue)
      settings.seed = static_cast<unsigned>(number());
    else if (a == "--matched-radii")
      settings.matchedRadii = true;
    else if (a == "--stages" && hasValue)
    {
      const std::string stages = argv[++i];
      if (stages == "refine")
        settings.stages = isotet::bench::CgalStages::Refine;
      else if (stages == "odt")
        settings.stages = isotet::bench::CgalStages::Odt;
      else if (stages == "full")
        settings.stages = isotet::bench::CgalStages::OdtPerturbExude;
      else
      {
        std::fprintf(stderr, "error: unknown --stages '%s'\n%s", stages.c_str(), Usage);
        return 1;
      }
    }
    else if (a.rfind("--", 0) == 0)
    {
      std::fprintf(stderr, "error: unknown or incomplete option '%s'\n%s", a.c_str(), Usage);
      return 1;
    }
    else if (in.empty())
      in = a;
    else if (out.empty())
      out = a;
    else
    {
      std::fprintf(stderr, "error: more than two files\n%s", Usage);
      return 1;
    }
  }
  if (in.empty() || out.empty() || !(settings.size > 0) || !(settings.approximation > 0))
  {
    std::fprintf(stderr, "error: need IN, OUT, --size and --approx\n%s", Usage);
    return 1;
  }
  try
  {
    const isotet::SurfaceInput surface = isotet::readSurfaceFile(in);
    isotet::bench::writeMedit(isotet::bench::runMakeMesh3(surface, settings), out);
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
