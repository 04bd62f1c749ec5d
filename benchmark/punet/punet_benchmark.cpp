// The PUNet denoising protocol of the point-cloud denoising literature (ScoreDenoise and the methods
// compared with it since): ours and the peers on the data set's clean Poisson-disk clouds with
// Gaussian noise of 1/2/3% of the unit-sphere radius, scored by CD and P2M (x1e4) as published.
// The peers are oracle-tuned: per resolution and noise level, each peer's grid point with the best
// mean CD over the shapes (chosen on the ground truth). Usage: nonlocal_punet_benchmark --help
#include "method_spec.h"
#include "protocol.h"
#include "resources.h"
#include "runners.h"

#include <CGAL/Nonlocal_smoothing/support/mesh_sampling.h>
#include <CGAL/Nonlocal_smoothing/support/punet_protocol.h>
#include <CGAL/Nonlocal_smoothing/support/smoothing_options.h>
#include <CGAL/version.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace NS = CGAL::Nonlocal_smoothing::support;
namespace fs = std::filesystem;
using namespace nonlocal_benchmark;

namespace {

struct Options
{
  std::string data = NONLOCAL_PUNET_DATA_DIR;
  std::vector<std::string> shapes; // empty: every shape with a mesh and the clouds
  std::vector<std::size_t> sizes = {10000, 50000};
  std::vector<double> noise = {0.01, 0.02, 0.03};
  std::string methods_file = NONLOCAL_PUNET_BENCHMARK_DIR "/methods_punet.txt";
  std::string out = "punet_results";
  unsigned int seed = 1;
  bool check = false;
  bool skip_if_no_data = false;
  std::string command_line;
};

namespace po = boost::program_options;

const po::options_description& all_options()
{
  static const po::options_description all = [] {
    po::options_description d("Options");
    d.add_options()
      ("data", po::value<std::string>()->value_name("DIR"),
       "a directory with meshes/NAME.off and pointclouds/N_poisson/NAME.xyz (default: the archive "
       "unpacked at configure time, CMake cache variable NONLOCAL_PUNET_ARCHIVE)")
      ("shapes", po::value<std::string>()->value_name("A,B,..."),
       "shapes to run (default: every mesh with a cloud at each resolution)")
      ("n", po::value<std::string>()->value_name("N[,N2]"), "resolutions (default 10000,50000)")
      ("noise", po::value<std::string>()->value_name("L1,L2,..."),
       "noise sigma as a fraction of the clean cloud's unit-sphere radius (default 0.01,0.02,0.03)")
      ("methods", po::value<std::string>()->value_name("FILE"),
       "method list; NAME/VARIANT rows form one method's grid (default benchmark/punet/methods_punet.txt)")
      ("out", po::value<std::string>()->value_name("DIR"),
       "output directory: results.csv (every row), means.csv, results.md (default ./punet_results)")
      ("seed", po::value<std::string>()->value_name("S"), "base seed of the noise (default 1)")
      ("check", "fail unless every score is finite, the noisy input's mean CD is of the protocol's "
                "magnitude and the default call improves on the noisy input's mean CD")
      ("skip-if-no-data", "exit with code 77 (a skipped test) when the data directory is absent")
      ("quick", "--shapes bunny,cad,ccylinder --n 10000 --noise 0.02 --check, methods_punet_quick.txt "
                "unless --methods is given (the CI test)")
      ("help,h", "this help");
    return d;
  }();
  return all;
}

Options parse(int argc, char** argv)
{
  Options o;
  bool methods_given = false, quick = false;
  for(int i = 0; i < argc; ++i)
    o.command_line += (i ? " " : "") + std::string(argv[i]);
  const NS::Command_line command_line =
    NS::parse_command_line(std::vector<std::string>(argv + 1, argv + argc), all_options());
  if(!command_line.positional.empty())
    throw NS::Option_error("unexpected argument '" + command_line.positional.front() + "' (see --help)");
  for(const NS::Command_line::Option& option : command_line.others)
  {
    const std::string& a = option.name;
    const std::string& v = option.value;
    if(a == "help")
    {
      std::cout << "nonlocal_punet_benchmark [options]\n" << all_options();
      std::exit(0);
    }
    else if(a == "data") o.data = v;
    else if(a == "shapes") o.shapes = split(v, ',');
    else if(a == "n")
    {
      o.sizes.clear();
      for(const std::string& item : split(v, ','))
        o.sizes.push_back(std::size_t(NS::parse_unsigned(option.written, item, 1, 1u << 30)));
    }
    else if(a == "noise")
    {
      o.noise.clear();
      for(const std::string& item : split(v, ','))
        o.noise.push_back(NS::parse_number(option.written, item, 0, true));
    }
    else if(a == "methods") { o.methods_file = v; methods_given = true; }
    else if(a == "out") o.out = v;
    else if(a == "seed") o.seed = unsigned(NS::parse_unsigned(option.written, v, 0, 0xffffffffu));
    else if(a == "check") o.check = true;
    else if(a == "skip-if-no-data") o.skip_if_no_data = true;
    else if(a == "quick")
    {
      // At its place on the command line: options after it change the quick protocol.
      o.shapes = {"bunny", "cad", "ccylinder"};
      o.sizes = {10000};
      o.noise = {0.02};
      o.check = true;
      quick = true;
    }
  }
  if(quick && !methods_given)
    o.methods_file = NONLOCAL_PUNET_BENCHMARK_DIR "/methods_punet_quick.txt";
  if(o.sizes.empty() || o.noise.empty())
    throw std::invalid_argument("empty size or noise list");
  return o;
}

std::string cloud_path(const Options& o, std::size_t n, const std::string& shape)
{
  return o.data + "/pointclouds/" + std::to_string(n) + "_poisson/" + shape + ".xyz";
}

std::string mesh_path(const Options& o, const std::string& shape) { return o.data + "/meshes/" + shape + ".off"; }

std::vector<std::string> find_shapes(const Options& o)
{
  if(!o.shapes.empty())
    return o.shapes;
  std::vector<std::string> shapes;
  for(const auto& entry : fs::directory_iterator(o.data + "/meshes"))
  {
    if(entry.path().extension() != ".off")
      continue;
    const std::string shape = entry.path().stem().string();
    bool complete = true;
    for(std::size_t n : o.sizes)
      complete = complete && fs::exists(cloud_path(o, n, shape));
    if(complete)
      shapes.push_back(shape);
  }
  std::sort(shapes.begin(), shapes.end());
  if(shapes.empty())
    throw std::runtime_error("no shape with a mesh and the clouds in '" + o.data + "'");
  return shapes;
}

// The noise of a shape depends on its name, the resolution, the level and the base seed only (FNV-1a
// of the name): the same noisy cloud whatever else the run holds.
std::uint64_t shape_noise_seed(const std::string& shape, std::size_t n, double level, unsigned int seed)
{
  std::uint64_t h = 1469598103934665603ull;
  for(char c : shape + ":" + std::to_string(n))
    h = (h ^ std::uint64_t(static_cast<unsigned char>(c))) * 1099511628211ull;
  return h ^ noise_seed(seed, level);
}

// A method's grid: the rows NAME/VARIANT of the methods file share the group NAME.
std::string group_of(const std::string& method) { return method.substr(0, method.find('/')); }

struct Row
{
  std::string shape;
  std::size_t n = 0;
  double noise = 0;
  std::string method, group, params, notes;
  double cd = 0, p2m = 0, p2m_points = 0, p2m_triangles = 0, seconds = 0;
  std::size_t output_points = 0;
  bool skipped = false;
};

struct Cell
{
  std::size_t n;
  double noise;
  bool operator<(const Cell& c) const { return n != c.n ? n < c.n : noise < c.noise; }
};

std::string percent(double level)
{
  std::ostringstream s;
  s << level * 100 << "%";
  return s.str();
}

std::string cell_name(const Cell& c) { return std::to_string(c.n / 1000) + "k " + percent(c.noise); }

std::string fixed(double v, int digits = 2)
{
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

std::string csv_field(const std::string& s)
{
  std::string q = "\"";
  for(char c : s)
    q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// The chosen grid point of each group in a cell: the best mean CD over the shapes.
struct Choice
{
  std::string method, params;
  double cd = 0, p2m = 0;
  std::size_t grid = 0, shapes = 0;
};

std::map<Cell, std::map<std::string, Choice> > choose(const std::vector<Row>& rows)
{
  struct Sum { double cd = 0, p2m = 0; std::size_t count = 0; std::string params; };
  std::map<Cell, std::map<std::string, Sum> > sums;
  std::map<Cell, std::set<std::string> > shapes;
  for(const Row& r : rows)
  {
    if(r.skipped)
      continue;
    Sum& s = sums[Cell{r.n, r.noise}][r.method];
    s.cd += r.cd;
    s.p2m += r.p2m;
    ++s.count;
    if(s.params.empty())
      s.params = r.params;
    shapes[Cell{r.n, r.noise}].insert(r.shape);
  }
  std::map<Cell, std::map<std::string, Choice> > out;
  for(const auto& cell : sums)
  {
    const std::size_t n_shapes = shapes[cell.first].size();
    for(const auto& m : cell.second)
    {
      if(m.second.count != n_shapes)
        continue; // a grid point must have run on every shape to be chosen
      Choice& c = out[cell.first][group_of(m.first)];
      ++c.grid;
      const double cd = m.second.cd / double(n_shapes);
      if(c.method.empty() || cd < c.cd)
      {
        c.method = m.first;
        c.params = m.second.params;
        c.cd = cd;
        c.p2m = m.second.p2m / double(n_shapes);
      }
      c.shapes = n_shapes;
    }
  }
  return out;
}

std::string load_average()
{
  std::ifstream in("/proc/loadavg");
  std::string one, five, fifteen;
  if(!(in >> one >> five >> fifteen))
    return "unknown";
  return one + " " + five + " " + fifteen;
}

std::string now()
{
  std::time_t t = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", std::gmtime(&t));
  return buf;
}

void write_reports(const Options& o, const std::vector<Method>& methods, const std::vector<Row>& rows,
                   const std::string& started, double seconds)
{
  const auto chosen = choose(rows);
  std::vector<std::string> groups;
  std::map<std::string, std::size_t> grid_size;
  for(const Method& m : methods)
  {
    const std::string g = group_of(m.name);
    if(!grid_size.count(g))
      groups.push_back(g);
    ++grid_size[g];
  }

  std::ofstream means(o.out + "/means.csv");
  means << "n,noise,method,chosen,grid_points,shapes,cd_x1e4,p2m_x1e4,params\n";
  for(const auto& cell : chosen)
    for(const std::string& g : groups)
    {
      auto it = cell.second.find(g);
      if(it == cell.second.end())
        continue;
      const Choice& c = it->second;
      means << cell.first.n << "," << cell.first.noise << "," << g << "," << c.method << "," << c.grid << ","
            << c.shapes << "," << std::setprecision(6) << c.cd * 1e4 << "," << c.p2m * 1e4 << ","
            << csv_field(c.params) << "\n";
    }

  std::ofstream md(o.out + "/results.md");
  md << "# PUNet protocol, training split: CD / P2M (x1e4)\n\n"
     << "Command: `" << o.command_line << "`  \nMethods: `" << fs::path(o.methods_file).filename().string()
     << "`, seed " << o.seed << ", started " << started << ", " << fixed(seconds, 0) << " s; load average at the end "
     << load_average() << ", CGAL " << CGAL_VERSION_STR << ", " << (have_pcl() ? "PCL" : "no PCL") << ".\n\n"
     << "**The peers are oracle-tuned**: for each resolution and noise level, each peer's grid point "
     << "with the lowest mean CD over the shapes, chosen on the ground truth (grid size in brackets); "
     << "ours (`default`: the call with no parameter; `paper`: `variant(PAPER)`) and `noisy` have one point. "
     << "P2M is that of the point chosen by CD.\n\n";
  md << "## Mean over the shapes\n\n| method |";
  for(const auto& cell : chosen)
    md << " " << cell_name(cell.first) << " (" << cell.second.begin()->second.shapes << " shapes) |";
  md << "\n|---|";
  for(std::size_t i = 0; i < chosen.size(); ++i)
    md << "---|";
  md << "\n";
  for(const std::string& g : groups)
  {
    md << "| " << g << (grid_size[g] > 1 ? " [" + std::to_string(grid_size[g]) + "]" : "") << " |";
    for(const auto& cell : chosen)
    {
      auto it = cell.second.find(g);
      md << " " << (it == cell.second.end() ? "skipped" : fixed(it->second.cd * 1e4) + " / " + fixed(it->second.p2m * 1e4))
         << " |";
    }
    md << "\n";
  }
  md << "\n## Chosen grid points\n\n| method | cell | chosen | parameters |\n|---|---|---|---|\n";
  for(const auto& cell : chosen)
    for(const std::string& g : groups)
    {
      auto it = cell.second.find(g);
      if(it != cell.second.end() && grid_size[g] > 1)
        md << "| " << g << " | " << cell_name(cell.first) << " | " << it->second.method << " | " << it->second.params << " |\n";
    }

  // Per shape, the chosen grid points.
  std::map<Cell, std::map<std::string, std::map<std::string, const Row*> > > by_shape;
  for(const Row& r : rows)
    by_shape[Cell{r.n, r.noise}][r.shape][r.method] = &r;
  for(const auto& cell : by_shape)
  {
    md << "\n## Per shape, " << cell_name(cell.first) << "\n\n| shape |";
    for(const std::string& g : groups)
      md << " " << g << " |";
    md << "\n|---|";
    for(std::size_t i = 0; i < groups.size(); ++i)
      md << "---|";
    md << "\n";
    const auto& choice = chosen.count(cell.first) ? chosen.at(cell.first) : std::map<std::string, Choice>();
    for(const auto& shape : cell.second)
    {
      md << "| " << shape.first << " |";
      for(const std::string& g : groups)
      {
        auto c = choice.find(g);
        const Row* r = nullptr;
        if(c != choice.end() && shape.second.count(c->second.method))
          r = shape.second.at(c->second.method);
        md << " " << (r && !r->skipped ? fixed(r->cd * 1e4) + " / " + fixed(r->p2m * 1e4) : std::string("-")) << " |";
      }
      md << "\n";
    }
  }
}

// The literature's noisy-input CD (x1e4) on the test split, per cell (shared/data README): the
// noisy row of this split must be of the same magnitude, or the noise or the metric is wrong.
double literature_noisy_cd(std::size_t n, double level)
{
  const std::map<std::pair<std::size_t, long>, double> table = {
    {{10000, 1}, 3.69}, {{10000, 2}, 7.94}, {{10000, 3}, 13.38},
    {{50000, 1}, 1.87}, {{50000, 2}, 5.05}, {{50000, 3}, 9.84}};
  auto it = table.find({n, std::lround(level * 100)});
  if(it == table.end() || std::abs(level * 100 - double(std::lround(level * 100))) > 1e-9)
    return 0;
  return it->second;
}

int check(const std::vector<Row>& rows)
{
  int failures = 0;
  for(const Row& r : rows)
    if(!r.skipped && (!std::isfinite(r.cd) || !std::isfinite(r.p2m) || r.output_points == 0))
    {
      std::cerr << "check: " << r.method << " on " << r.shape << ": non-finite score or no output point\n";
      ++failures;
    }
  const auto chosen = choose(rows);
  for(const auto& cell : chosen)
  {
    auto noisy = cell.second.find("noisy"), ours = cell.second.find("default");
    if(noisy == cell.second.end() || ours == cell.second.end())
    {
      std::cerr << "check: " << cell_name(cell.first) << ": the noisy and default rows are needed\n";
      ++failures;
      continue;
    }
    const double expected = literature_noisy_cd(cell.first.n, cell.first.noise);
    const double got = noisy->second.cd * 1e4;
    if(expected > 0 && !(got > 0.6 * expected && got < 1.6 * expected))
    {
      std::cerr << "check: " << cell_name(cell.first) << ": noisy CD " << got << " x1e4, the protocol gives ~"
                << expected << " (test split)\n";
      ++failures;
    }
    if(!(ours->second.cd < noisy->second.cd))
    {
      std::cerr << "check: " << cell_name(cell.first) << ": the default call (CD " << ours->second.cd * 1e4
                << ") does not improve on the noisy input (" << got << ")\n";
      ++failures;
    }
    std::cout << "check " << cell_name(cell.first) << ": noisy CD " << fixed(got) << " (literature, test split: "
              << expected << "), default " << fixed(ours->second.cd * 1e4) << "\n";
  }
  return failures;
}

} // namespace

int main(int argc, char** argv)
{
  Options o;
  try
  {
    o = parse(argc, argv);
  }
  catch(const std::exception& e)
  {
    std::cerr << "nonlocal_punet_benchmark: " << e.what() << "\n";
    return 2;
  }
  if(!fs::is_directory(o.data + "/meshes"))
  {
    std::cerr << "nonlocal_punet_benchmark: no data directory '" << o.data
              << "' (meshes/, pointclouds/); give --data DIR or configure with NONLOCAL_PUNET_ARCHIVE\n";
    if(o.skip_if_no_data)
    {
      std::cout << "SKIP: no PUNet data\n";
      return 77;
    }
    return 1;
  }
  try
  {
    const std::vector<Method> methods = read_methods(o.methods_file);
    for(const Method& m : methods)
      if(m.family == "nonlocal")
        check_nonlocal_method(m);
    const std::vector<std::string> shapes = find_shapes(o);
    fs::create_directories(o.out);
    std::ofstream csv(o.out + "/results.csv");
    csv << "shape,n,noise,method,group,cd_x1e4,p2m_x1e4,p2m_points_x1e4,p2m_triangles_x1e4,seconds,output_points,"
           "params,notes\n";
    const std::string started = now();
    Timer total;
    std::vector<Row> rows;
    for(std::size_t n : o.sizes)
      for(const std::string& shape : shapes)
      {
        // The clean cloud in its unit-sphere frame; the mesh in the frame of its own vertices.
        const std::vector<NS::Point_3> clean_original = NS::read_xyz_points(cloud_path(o, n, shape));
        const NS::Unit_sphere_frame clean_frame = NS::unit_sphere_frame(clean_original);
        std::vector<NS::Point_3> clean;
        for(const NS::Point_3& p : clean_original)
          clean.push_back(clean_frame.to_normalized(p));
        NS::Surface_mesh mesh = NS::read_mesh(mesh_path(o, shape));
        const NS::Unit_sphere_frame mesh_frame = NS::unit_sphere_frame(mesh);
        for(auto v : vertices(mesh))
          mesh.point(v) = mesh_frame.to_normalized(mesh.point(v));
        const NS::Punet_point_to_mesh p2m(mesh);

        for(double level : o.noise)
        {
          // sigma = level x the radius, which is 1 in this frame; the point order is kept.
          std::vector<NS::Point_3> noisy = clean;
          NS::add_gaussian_noise(noisy, level, shape_noise_seed(shape, n, level, o.seed));
          for(const Method& m : methods)
          {
            std::vector<NS::Point_3> points = noisy;
            const Run_output run = run_method(m, points);
            Row r;
            r.shape = shape;
            r.n = n;
            r.noise = level;
            r.method = m.name;
            r.group = group_of(m.name);
            r.params = run.params;
            r.notes = run.notes;
            r.seconds = run.seconds;
            r.skipped = run.skipped;
            r.output_points = points.size();
            if(!run.skipped && !points.empty())
            {
              r.cd = NS::punet_chamfer_distance(clean, points);
              // P2M: the result back to the data's coordinates, then into the mesh's frame.
              std::vector<NS::Point_3> in_mesh_frame;
              in_mesh_frame.reserve(points.size());
              for(const NS::Point_3& p : points)
                in_mesh_frame.push_back(mesh_frame.to_normalized(clean_frame.to_original(p)));
              const NS::Point_to_mesh d = p2m(in_mesh_frame);
              r.p2m = d.total();
              r.p2m_points = d.points_to_mesh;
              r.p2m_triangles = d.triangles_to_points;
            }
            csv << r.shape << "," << r.n << "," << r.noise << "," << r.method << "," << r.group << ","
                << std::setprecision(6) << r.cd * 1e4 << "," << r.p2m * 1e4 << "," << r.p2m_points * 1e4 << ","
                << r.p2m_triangles * 1e4 << "," << r.seconds << "," << r.output_points << "," << csv_field(r.params)
                << "," << csv_field(r.notes) << std::endl; // flushed: a stopped run keeps its rows
            rows.push_back(r);
          }
          std::cout << shape << " " << n << " " << percent(level) << " done (" << fixed(total.seconds(), 0)
                    << " s)" << std::endl;
        }
      }
    write_reports(o, methods, rows, started, total.seconds());
    std::cout << "wrote " << o.out << "/results.md, means.csv, results.csv in " << fixed(total.seconds(), 1) << " s\n";
    if(o.check)
    {
      const int failures = check(rows);
      if(failures)
      {
        std::cerr << "check: " << failures << " failure(s)\n";
        return 1;
      }
      std::cout << "check passed\n";
    }
  }
  catch(const std::exception& e)
  {
    std::cerr << "nonlocal_punet_benchmark: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
