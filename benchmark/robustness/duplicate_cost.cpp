// What repeated positions cost: the filter on a noisy sphere of N distinct points, then on the same
// points with repeats added (one position copied 10^5 times; every point repeated 4 more times),
// both variants, parallel. Repeats are collapsed before the pipelines run, so a duplicate-heavy
// cloud should cost about what its distinct points cost: the program prints the median wall and
// processor time of each case over a few runs and their ratios to the duplicate-free cloud (the
// processor time is the one to compare on a machine shared with other work).
//
// duplicate_cost [N = 20000] [runs = 3]
#include <CGAL/Simple_cartesian.h>
#include <CGAL/nonlocal_position_smooth_point_set.h>

#include <Eigen/Core>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <iomanip>
#include <iostream>
#include <random>
#include <string>
#include <vector>

typedef CGAL::Simple_cartesian<double> Kernel;
typedef Kernel::Point_3 Point;
namespace NL = CGAL::Nonlocal_smoothing;
namespace NLP = CGAL::Nonlocal_smoothing::parameters;

static std::vector<Point> noisy_sphere(std::size_t n, unsigned seed)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  std::vector<Point> pts;
  for(std::size_t i = 0; i < n; ++i)
  {
    Eigen::Vector3d d(g(rng), g(rng), g(rng));
    d.normalize();
    d += 0.01 * Eigen::Vector3d(g(rng), g(rng), g(rng));
    pts.emplace_back(d.x(), d.y(), d.z());
  }
  return pts;
}

struct Timing
{
  double wall = 0., cpu = 0.;
};

template <typename NP>
static Timing median_times(const std::vector<Point>& input, const NP& np, int runs, std::size_t& distinct)
{
  std::vector<double> wall, cpu;
  for(int r = 0; r < runs; ++r)
  {
    std::vector<Point> pts = input;
    const auto start = std::chrono::steady_clock::now();
    const std::clock_t cpu_start = std::clock();
    const NL::Statistics st = CGAL::nonlocal_position_smooth_point_set<CGAL::Parallel_tag>(pts, np);
    cpu.push_back(double(std::clock() - cpu_start) / CLOCKS_PER_SEC);
    wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    distinct = st.number_of_distinct_points;
  }
  std::sort(wall.begin(), wall.end());
  std::sort(cpu.begin(), cpu.end());
  return Timing{ wall[wall.size() / 2], cpu[cpu.size() / 2] };
}

template <typename NP>
static void measure(const char* variant, const NP& np, const std::vector<Point>& cloud, int runs)
{
  std::vector<Point> one_copied = cloud;
  one_copied.insert(one_copied.end(), 100000, cloud[cloud.size() / 2]);
  std::vector<Point> all_repeated;
  for(const Point& p : cloud)
    all_repeated.insert(all_repeated.end(), 5, p);

  std::size_t distinct = 0;
  const Timing base = median_times(cloud, np, runs, distinct);
  auto row = [&](const char* input, std::size_t points, const Timing& t)
  {
    std::cout << std::fixed << std::setprecision(2) << variant << " | " << input << " | " << points << " | "
              << distinct << " | " << t.wall << " s | " << t.cpu << " s | " << t.wall / base.wall << " | "
              << t.cpu / base.cpu << std::endl;
  };
  row("distinct only", cloud.size(), base);
  row("+ 10^5 copies of one point", one_copied.size(), median_times(one_copied, np, runs, distinct));
  row("every point 5 times", all_repeated.size(), median_times(all_repeated, np, runs, distinct));
}

int main(int argc, char** argv)
{
  const std::size_t n = argc > 1 ? std::size_t(std::atol(argv[1])) : 20000;
  const int runs = argc > 2 ? std::atoi(argv[2]) : 3;
  const std::vector<Point> cloud = noisy_sphere(n, 1);
  std::cout << "variant | input | points | distinct | wall | processor | wall ratio | processor ratio"
            << " (medians of " << runs << " runs)" << std::endl;
  measure("improved", CGAL::parameters::default_values(), cloud, runs); // default call: 2 iterations
  measure("paper", NLP::variant(NL::Variant::PAPER), cloud, runs);
  return EXIT_SUCCESS;
}
