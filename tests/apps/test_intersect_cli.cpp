// `ballast intersect` as a user runs it: output lines, exit codes, messages.
#include "run_command.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>

namespace {

using ballast::test::Result;
Result run(const std::string& args) { return ballast::test::runBallast(args); }

std::string writeFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string box(int id, double x0, double y0, double z0, double x1, double y1, double z1) {
  std::string s = std::to_string(id) + " 8 6\n";
  for (int i = 0; i < 8; ++i) {
    char line[128];
    std::snprintf(line, sizeof line, "%.17g %.17g %.17g\n", i & 1 ? x1 : x0, i & 2 ? y1 : y0, i & 4 ? z1 : z0);
    s += line;
  }
  return s + "0 2 3 1\n0 1 5 4\n1 3 7 5\n3 2 6 7\n2 0 4 6\n4 5 7 6\n";
}

}  // namespace

TEST(IntersectCli, BoxesGiveExactVolumeCentroidAndNormal) {
  const std::string f = writeFile("boxes.txt", "# two pairs\n" + box(0, 0, 0, 0, 1, 1, 1) + box(1, -1, -1, 0.75, 2, 2, 2) +
                                                   box(2, 0, 0, 0, 1, 1, 1) + box(3, 3, 0, 0, 4, 1, 1));
  for (const char* method : {"clip", "dual"}) {
    const Result r = run("intersect " + f + " --method " + method);
    EXPECT_EQ(r.code, 0) << r.out;
    EXPECT_EQ(r.out,
              "{\"pair\":0,\"volume\":0.25,\"centroid\":[0.5,0.5,0.875],\"normal\":[0,0,1],\"boundary_segments\":4}\n"
              "{\"pair\":1,\"volume\":0,\"boundary_segments\":0}\n")
        << method;
  }
}

TEST(IntersectCli, WritesAVtuForParaView) {
  const std::string vtu = ::testing::TempDir() + "/pairs.vtu";
  std::remove(vtu.c_str());
  const Result r = run("intersect " + std::string(BALLAST_SOURCE_DIR) + "/examples/pairs.txt --vtu " + vtu);
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 4);
  std::ifstream in(vtu);
  std::string head((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(head.find("<VTKFile type=\"UnstructuredGrid\""), std::string::npos);
  EXPECT_NE(head.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
  EXPECT_NE(head.find("Name=\"kind\""), std::string::npos);
  EXPECT_NE(head.find("<AppendedData encoding=\"raw\">"), std::string::npos);
}

TEST(IntersectCli, BadInputExitsTwoNamingTheLine) {
  const std::string bad = writeFile("bad.txt", box(0, 0, 0, 0, 1, 1, 1) + "1 8 6\n0 0 0\n1 0 zero\n");
  Result r = run("intersect " + bad);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("bad.txt:18: expected a vertex 'x y z', got '1 0 zero'"), std::string::npos) << r.out;

  const std::string odd = writeFile("odd.txt", box(0, 0, 0, 0, 1, 1, 1));
  r = run("intersect " + odd);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("odd.txt: holds 1 polyhedra; pairs need an even number"), std::string::npos) << r.out;

  r = run("intersect /nonexistent/file.txt");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("/nonexistent/file.txt: cannot open file"), std::string::npos) << r.out;

  r = run("intersect " + std::string(BALLAST_SOURCE_DIR) + "/examples/pairs.txt --method exact");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("--method"), std::string::npos) << r.out;

  const std::string good = writeFile("good.txt", box(0, 0, 0, 0, 1, 1, 1) + box(1, 0.5, 0, 0, 1, 1, 1));
  r = run("intersect " + good + " --vtu /nonexistent-dir/out.vtu");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("cannot write /nonexistent-dir/out.vtu"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"pair\":0,\"volume\":0.5"), std::string::npos);  // results printed before the failure
}

TEST(IntersectCli, HelpDescribesTheOutput) {
  const Result r = run("--help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("intersect"), std::string::npos);
  const Result s = run("intersect --help");
  EXPECT_EQ(s.code, 0);
  EXPECT_NE(s.out.find("boundary_segments"), std::string::npos);
  EXPECT_NE(s.out.find("--method"), std::string::npos);
}
