// The tool's run in tiles (`nonlocal_smooth --tile-points`, streamed through files) against the
// library's (CGAL::nonlocal_position_smooth_point_set_in_tiles(), in memory) on a noisy wavy sheet
// cut into 8 tiles: the same tiling rule and settings, so bitwise the same points; and with
// `--max-memory` large enough for one tile, bitwise the single run.
// Usage: test_tiled_tool TOOL WORKDIR

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/read_ply_points.h>
#include <CGAL/IO/write_ply_points.h>
#include <CGAL/Nonlocal_smoothing/support/compiled_pipelines.h>

#include "test_support.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <random>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel::Point_3 Point;
namespace NLP = CGAL::Nonlocal_smoothing::parameters;

namespace {

std::vector<Point> noisy_sheet()
{
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> jitter(-0.25, 0.25);
  std::normal_distribution<double> noise(0., 0.3);
  std::vector<Point> pts;
  for(int i = 0; i < 120; ++i)
    for(int j = 0; j < 120; ++j)
    {
      const double x = i + jitter(rng), y = j + jitter(rng);
      pts.emplace_back(x, y, 6. * std::sin(x / 15.) * std::cos(y / 20.) + noise(rng));
    }
  return pts;
}

std::vector<Point> read_points(const std::string& path)
{
  std::vector<Point> pts;
  std::ifstream in(path, std::ios::binary);
  CGAL::IO::set_binary_mode(in);
  NL_CHECK(CGAL::IO::read_PLY(in, std::back_inserter(pts)));
  return pts;
}

bool run_tool(const std::string& tool, const std::string& arguments)
{
  const std::string command = "'" + tool + "' " + arguments;
  std::cout << command << std::endl;
  return std::system(command.c_str()) == 0;
}

} // namespace

int main(int argc, char** argv)
{
  if(argc != 3)
  {
    std::cerr << "usage: test_tiled_tool TOOL WORKDIR" << std::endl;
    return 2;
  }
  const std::string tool = argv[1], dir = argv[2];
  const std::vector<Point> input = noisy_sheet();
  {
    std::ofstream os(dir + "/sheet.ply", std::ios::binary);
    CGAL::IO::set_binary_mode(os);
    os.precision(17);
    NL_CHECK(CGAL::IO::write_PLY(os, input));
  }

  NL_CHECK(run_tool(tool, "-k 12 --tile-points 1800 --quiet --force '" + dir + "/sheet.ply' '" + dir + "/tiles.ply'"));
  std::vector<Point> library = input;
  const CGAL::Nonlocal_smoothing::Statistics st =
    CGAL::nonlocal_position_smooth_point_set_in_tiles<CGAL::Parallel_tag>(library, 1800, NLP::number_of_neighbors(12));
  NL_CHECK(st.number_of_tiles == 8);
  NL_CHECK(read_points(dir + "/tiles.ply") == library);

  NL_CHECK(run_tool(tool, "-k 12 --max-memory 256 --sequential --quiet --force '" + dir + "/sheet.ply' '" + dir +
                            "/one_tile.ply'"));
  std::vector<Point> single = input;
  CGAL::nonlocal_position_smooth_point_set<CGAL::Parallel_tag>(single, NLP::number_of_neighbors(12));
  NL_CHECK(read_points(dir + "/one_tile.ply") == single);
  return nonlocal_test_result();
}
