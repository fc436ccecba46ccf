// Every file of the bad-input corpus (testing/data/bad) is refused with its own message.
#include "isotet/InputComplex.h"
#include "isotet/SurfaceIO.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

using namespace isotet;

namespace {
struct BadCase
{
  std::string file;
  std::string expected;
};

std::vector<BadCase> readManifest()
{
  std::vector<BadCase> cases;
  std::ifstream in(std::string(ISOTET_TEST_DATA_DIR) + "/bad/expected.txt");
  std::string line;
  while (std::getline(in, line))
  {
    if (line.empty() || line[0] == '#')
      continue;
    const auto tab = line.find('\t');
    cases.push_back({line.substr(0, tab), line.substr(tab + 1)});
  }
  return cases;
}

/// The message the core gives for a file: from the reader or from validation.
std::string coreError(const std::string& path)
{
  try
  {
    InputComplex::build(readSurfaceFile(path));
  }
  catch (const std::exception& e)
  {
    return e.what();
  }
  return "";
}
} // namespace

TEST(BadCorpus, EveryOffFileIsRefusedWithItsMessage)
{
  const auto cases = readManifest();
  ASSERT_GE(cases.size(), 15u);
  int checked = 0;
  for (const auto& c : cases)
  {
    if (c.file.size() < 4 || c.file.substr(c.file.size() - 4) != ".off")
      continue; // other formats are read by VTK: the filter and isotet-mesh tests cover them
    const std::string message = coreError(std::string(ISOTET_TEST_DATA_DIR) + "/bad/" + c.file);
    EXPECT_NE(message.find(c.expected), std::string::npos) << c.file << ": got '" << message << "'";
    ++checked;
  }
  EXPECT_GE(checked, 15);
}

TEST(BadCorpus, HeaderAnnouncingMoreThanTheFileHoldsIsRefused)
{
  std::istringstream in("OFF\n2000000000 2000000000 0\n0 0 0\n");
  try
  {
    readSurface(in, "off", "huge.off");
    FAIL() << "expected an error";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_NE(std::string(e.what()).find("more than the file holds"), std::string::npos) << e.what();
  }
}

TEST(BadCorpus, FaceAnnouncingBillionsOfVerticesIsRefused)
{
  // Found by the fuzzer: CGAL's OFF reader sized the face before reading it.
  std::istringstream in("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4000000000 0 1 2\n");
  try
  {
    readSurface(in, "off", "face.off");
    FAIL() << "expected an error";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_NE(std::string(e.what()).find("a face has 4000000000 vertices"), std::string::npos) << e.what();
  }
}
