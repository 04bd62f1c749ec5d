// The scanner-like benchmark: CGAL's meshes and PUNet training meshes sampled by rays from three
// sensor stations (scanner_protocol.h): density falling with the range squared and anisotropic
// (scan lines), occlusions, noise along the ray growing with the range, mixed pixels at depth
// discontinuities. Ours and the peers are scored against the clean hits of the rays (CD) and the
// mesh (P2M: mean squared distance of the result points to the surface), x1e4, in the unit-sphere
// frame of the mesh vertices. The peers are oracle-tuned per noise level, as in the PUNet
// benchmark: each peer's grid point with the best mean CD over the shapes, chosen on the ground
// truth. Usage: nonlocal_scanner_benchmark --help
#include "method_spec.h"
#include "report_format.h"
#include "resources.h"
#include "runners.h"
#include "scanner_protocol.h"

#include <CGAL/Nonlocal_smoothing/support/metrics.h>
#include <CGAL/Nonlocal_smoothing/support/smoothing_options.h>
#include <CGAL/version.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace NS = CGAL::Nonlocal_smoothing::support;
namespace SC = nonlocal_benchmark::scanner;
namespace fs = std::filesystem;
using namespace nonlocal_benchmark;

namespace {

// The fixed subset (benchmark/README.md, "Scanner-like benchmark"): CGAL's four meshes of the
// quality benchmark, and eight PUNet training shapes: sharp features (cad, pulley, sharp_sphere),
// smooth ones (bunny, cup, vaselion), thin parts (dino) and fine detail (julius). Not chinese_lion:
// it is the dragon of CGAL's ChineseDragon-10kv (the same scan within 0.1%).
const std::vector<std::string> default_cgal_shapes = {"fandisk_large", "armadillo", "bunny00", "ChineseDragon-10kv"};
const std::vector<std::string> default_punet_shapes = {"bunny", "cad", "cup", "dino", "julius", "pulley",
                                                       "sharp_sphere", "vaselion"};

struct Options
{
  std::string mesh_dir = NONLOCAL_MESH_DIR;
  std::string punet_data = NONLOCAL_PUNET_DATA_DIR;
  std::vector<std::string> cgal_shapes = default_cgal_shapes;
  std::vector<std::string> punet_shapes = default_punet_shapes;
  std::vector<double> levels = {0.005, 0.01, 0.02};
  double resolution = 1;
  double mixed_probability = SC::mixed_probability;
  std::string methods_file = NONLOCAL_SCANNER_BENCHMARK_DIR "/methods_scanner.txt";
  std::string out = "scanner_results";
  std::string save_scans;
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
      ("mesh-dir", po::value<std::string>()->value_name("DIR"),
       "CGAL's meshes, NAME.off (default: CGAL's data set unpacked at configure time from libcgal-demo)")
      ("punet-data", po::value<std::string>()->value_name("DIR"),
       "a directory with meshes/NAME.off, the PUNet layout (default: the archive unpacked at configure time)")
      ("cgal-shapes", po::value<std::string>()->value_name("A,B,..|none"),
       "CGAL meshes (default fandisk_large,armadillo,bunny00,ChineseDragon-10kv)")
      ("punet-shapes", po::value<std::string>()->value_name("A,B,..|none"),
       "PUNet meshes (default bunny,cad,cup,dino,julius,pulley,sharp_sphere,vaselion)")
      ("levels", po::value<std::string>()->value_name("L1,L2,.."),
       "range-noise sigma at the sensor distance, fraction of the radius (default 0.005,0.01,0.02)")
      ("resolution", po::value<std::string>()->value_name("F"),
       "divides the angular steps of the scan (default 1: 3k-23k points per shape, 10.5k on average)")
      ("mixed-probability", po::value<std::string>()->value_name("P"),
       "probability of a mixed pixel at a depth discontinuity (default 0.5; 0: no mixed pixels)")
      ("methods", po::value<std::string>()->value_name("FILE"),
       "method list; NAME/VARIANT rows form one method's grid (default benchmark/scanner/methods_scanner.txt)")
      ("out", po::value<std::string>()->value_name("DIR"),
       "output directory: results.csv (every row), means.csv, scans.csv, results.md (default ./scanner_results)")
      ("save-scans", po::value<std::string>()->value_name("DIR"),
       "also write each noisy scan and its clean hits as SHAPE_LEVEL_{noisy,clean}.xyz")
      ("seed", po::value<std::string>()->value_name("S"), "base seed of the scans (default 1)")
      ("check", "fail unless every score is finite and the default call improves on the noisy input's "
                "mean CD and P2M at every level")
      ("skip-if-no-data", "exit with code 77 (a skipped test) when no mesh can be found")
      ("quick", "--cgal-shapes fandisk_large,armadillo --punet-shapes cad --levels 0.01 --check, "
                "methods_scanner_quick.txt unless --methods is given (the CI test)")
      ("help,h", "this help");
    return d;
  }();
  return all;
}

std::vector<std::string> shape_list(const std::string& v)
{
  return v == "none" ? std::vector<std::string>() : split(v, ',');
}

Options parse(int argc, char** argv)
{
  Options o;
  bool methods_given = false, quick = false;
  o.command_line = command_line_of(argc, argv);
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
      std::cout << "nonlocal_scanner_benchmark [options]\n" << all_options();
      std::exit(0);
    }
    else if(a == "mesh-dir") o.mesh_dir = v;
    else if(a == "punet-data") o.punet_data = v;
    else if(a == "cgal-shapes") o.cgal_shapes = shape_list(v);
    else if(a == "punet-shapes") o.punet_shapes = shape_list(v);
    else if(a == "levels")
    {
      o.levels.clear();
      for(const std::string& item : split(v, ','))
        o.levels.push_back(NS::parse_number(option.written, item, 0, true));
    }
    else if(a == "resolution") o.resolution = NS::parse_number(option.written, v, 0, false);
    else if(a == "mixed-probability")
    {
      o.mixed_probability = NS::parse_number(option.written, v, 0, true);
      if(o.mixed_probability > 1)
        throw NS::Option_error(option.written + ": expected a probability in [0, 1], got '" + v + "'");
    }
    else if(a == "methods") { o.methods_file = v; methods_given = true; }
    else if(a == "out") o.out = v;
    else if(a == "save-scans") o.save_scans = v;
    else if(a == "seed") o.seed = unsigned(NS::parse_unsigned(option.written, v, 0, 0xffffffffu));
    else if(a == "check") o.check = true;
    else if(a == "skip-if-no-data") o.skip_if_no_data = true;
    else if(a == "quick")
    {
      // At its place on the command line: options after it change the quick protocol.
      // Two of CGAL's meshes, which CI has, so that the check does not rest on one shape.
      o.cgal_shapes = {"fandisk_large", "armadillo"};
      o.punet_shapes = {"cad"};
      o.levels = {0.01};
      o.check = true;
      quick = true;
    }
  }
  if(quick && !methods_given)
    o.methods_file = NONLOCAL_SCANNER_BENCHMARK_DIR "/methods_scanner_quick.txt";
  if(o.levels.empty())
    throw std::invalid_argument("empty level list");
  return o;
}

struct Shape
{
  std::string name, path, source;
};

// The shapes whose mesh exists; a missing data directory drops its shapes with a warning (CI has
// CGAL's meshes, not the PUNet archive), a missing mesh in a present directory is an error.
std::vector<Shape> find_shapes(const Options& o)
{
  std::vector<Shape> shapes;
  std::set<std::string> names;
  const auto add = [&](const std::vector<std::string>& list, const std::string& dir, const std::string& source) {
    if(list.empty())
      return;
    if(!fs::is_directory(dir))
    {
      std::cerr << "nonlocal_scanner_benchmark: no " << source << " meshes in '" << dir << "': skipping "
                << list.size() << " shape(s)\n";
      return;
    }
    for(const std::string& name : list)
    {
      const std::string path = dir + "/" + name + ".off";
      if(!fs::exists(path))
        throw std::runtime_error("no mesh '" + path + "'");
      if(!names.insert(name).second)
        throw std::runtime_error("two shapes named '" + name + "'");
      shapes.push_back(Shape{name, path, source});
    }
  };
  add(o.cgal_shapes, o.mesh_dir, "CGAL");
  add(o.punet_shapes, o.punet_data + "/meshes", "PUNet");
  return shapes;
}

std::string group_of(const std::string& method) { return method.substr(0, method.find('/')); }

struct Row
{
  std::string shape;
  double level = 0;
  std::string method, group, params, notes;
  double cd = 0, p2m = 0, seconds = 0;
  std::size_t output_points = 0;
  bool skipped = false;
};

struct Scan_summary
{
  std::string shape, source;
  double level = 0;
  std::size_t rays = 0, points = 0, mixed = 0;
  std::vector<std::size_t> per_sensor;
  double min_range = 0, mean_range = 0, max_range = 0;
};

// Per level, each group's grid point with the lowest mean CD over the shapes (oracle tuning).
struct Choice
{
  std::string method, params;
  double cd = 0, p2m = 0;
  std::size_t grid = 0, shapes = 0;
};

std::map<double, std::map<std::string, Choice> > choose(const std::vector<Row>& rows)
{
  struct Sum { double cd = 0, p2m = 0; std::size_t count = 0; std::string params; };
  std::map<double, std::map<std::string, Sum> > sums;
  std::map<double, std::set<std::string> > shapes;
  for(const Row& r : rows)
  {
    if(r.skipped)
      continue;
    Sum& s = sums[r.level][r.method];
    s.cd += r.cd;
    s.p2m += r.p2m;
    ++s.count;
    if(s.params.empty())
      s.params = r.params;
    shapes[r.level].insert(r.shape);
  }
  std::map<double, std::map<std::string, Choice> > out;
  for(const auto& level : sums)
  {
    const std::size_t n_shapes = shapes[level.first].size();
    for(const auto& m : level.second)
    {
      if(m.second.count != n_shapes)
        continue; // a grid point must have run on every shape to be chosen
      Choice& c = out[level.first][group_of(m.first)];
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

std::string score(double cd, double p2m) { return fixed(cd * 1e4) + " / " + fixed(p2m * 1e4); }

void write_reports(const Options& o, const std::vector<Method>& methods, const std::vector<Row>& rows,
                   const std::vector<Scan_summary>& scans, const std::string& started, double seconds)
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
  means << "level,method,chosen,grid_points,shapes,cd_x1e4,p2m_x1e4,params\n";
  for(const auto& level : chosen)
    for(const std::string& g : groups)
    {
      auto it = level.second.find(g);
      if(it == level.second.end())
        continue;
      const Choice& c = it->second;
      means << level.first << "," << g << "," << c.method << "," << c.grid << "," << c.shapes << ","
            << std::setprecision(6) << c.cd * 1e4 << "," << c.p2m * 1e4 << "," << csv_field(c.params) << "\n";
    }

  std::ofstream md(o.out + "/results.md");
  std::set<std::string> sources;
  for(const Scan_summary& s : scans)
    sources.insert(s.source);
  md << "# Scanner-like benchmark: CD / P2M (x1e4)\n\n"
     << "Command: `" << o.command_line << "`  \nMethods: `" << fs::path(o.methods_file).filename().string()
     << "`, seed " << o.seed << ", resolution " << o.resolution << ", mixed-pixel probability "
     << o.mixed_probability << ", started " << started << ", "
     << fixed(seconds, 0) << " s; load average at the end " << load_average() << ", CGAL " << CGAL_VERSION_STR
     << ", " << (have_pcl() ? "PCL" : "no PCL") << ".\n\n"
     << "Three sensor stations at 2.5 radii, rays on an azimuth/elevation grid (0.27 x 0.8 degree), first hit, "
     << "range noise sigma = a + b range (level = sigma at 2.5 radii, half constant, half proportional), mixed "
     << "pixels at range jumps > 0.2 radius; benchmark/README.md, \"Scanner-like "
     << "benchmark\". All in the unit-sphere frame of the mesh vertices. CD: against the clean hits of the "
     << "rays (the visible surface at the scan's density); P2M: mean over the result points of the squared "
     << "distance to the mesh (one-sided: the occluded surface has no point to be scored against).\n\n"
     << "**The peers are oracle-tuned**: for each noise level, each peer's grid point with the lowest mean "
     << "CD over the shapes, chosen on the ground truth (grid size in brackets); ours (`default`: the call "
     << "with no parameter; `paper`: `variant(PAPER)`) and `noisy` have one point. P2M is that of the point "
     << "chosen by CD.\n\n";
  md << "## Mean over the shapes\n\n| method |";
  for(const auto& level : chosen)
    md << " " << percent(level.first) << " (" << level.second.begin()->second.shapes << " shapes) |";
  md << "\n|---|";
  for(std::size_t i = 0; i < chosen.size(); ++i)
    md << "---|";
  md << "\n";
  for(const std::string& g : groups)
  {
    md << "| " << g << (grid_size[g] > 1 ? " [" + std::to_string(grid_size[g]) + "]" : "") << " |";
    for(const auto& level : chosen)
    {
      auto it = level.second.find(g);
      md << " " << (it == level.second.end() ? std::string("skipped") : score(it->second.cd, it->second.p2m)) << " |";
    }
    md << "\n";
  }

  // The targets: the default call's mean against the best tuned peer, and per shape against the input.
  std::map<double, std::map<std::string, std::map<std::string, const Row*> > > by_shape;
  for(const Row& r : rows)
    by_shape[r.level][r.shape][r.method] = &r;
  md << "\n## The default call against the tuned peers and the input\n\n"
     << "| level | default CD | best peer CD | default P2M | best peer P2M | shapes where the default call does "
        "not improve on the input: CD; P2M |\n|---|---|---|---|---|---|\n";
  for(const auto& level : chosen)
  {
    auto ours = level.second.find("default");
    if(ours == level.second.end())
      continue;
    std::string best_cd_peer, best_p2m_peer;
    double best_cd = 0, best_p2m = 0;
    for(const auto& c : level.second)
    {
      if(c.first == "default" || c.first == "noisy" || c.first == "paper")
        continue;
      if(best_cd_peer.empty() || c.second.cd < best_cd)
      {
        best_cd = c.second.cd;
        best_cd_peer = c.first;
      }
      if(best_p2m_peer.empty() || c.second.p2m < best_p2m)
      {
        best_p2m = c.second.p2m;
        best_p2m_peer = c.first;
      }
    }
    std::string worse_cd, worse_p2m;
    for(const auto& shape : by_shape[level.first])
    {
      if(!shape.second.count("default") || !shape.second.count("noisy"))
        continue;
      const Row& d = *shape.second.at("default");
      const Row& n = *shape.second.at("noisy");
      // "unchanged" within 1e-4 relative (the call may leave a cloud as it is), else the excess.
      const auto not_better = [&](double ours, double input, std::string& list) {
        if(ours < input * (1 - 1e-4))
          return;
        list += (list.empty() ? "" : ", ") + shape.first +
                (ours <= input * (1 + 1e-4) ? std::string(" (unchanged)")
                                             : " (+" + fixed(100 * (ours / input - 1), 1) + "%)");
      };
      not_better(d.cd, n.cd, worse_cd);
      not_better(d.p2m, n.p2m, worse_p2m);
    }
    md << "| " << percent(level.first) << " | " << fixed(ours->second.cd * 1e4) << " | "
       << (best_cd_peer.empty() ? "-" : fixed(best_cd * 1e4) + " (" + best_cd_peer + ")") << " | "
       << fixed(ours->second.p2m * 1e4) << " | "
       << (best_p2m_peer.empty() ? "-" : fixed(best_p2m * 1e4) + " (" + best_p2m_peer + ")") << " | "
       << (worse_cd.empty() ? "none" : worse_cd) << "; " << (worse_p2m.empty() ? "none" : worse_p2m) << " |\n";
  }

  md << "\n## Chosen grid points\n\n| method | level | chosen | parameters |\n|---|---|---|---|\n";
  for(const auto& level : chosen)
    for(const std::string& g : groups)
    {
      auto it = level.second.find(g);
      if(it != level.second.end() && grid_size[g] > 1)
        md << "| " << g << " | " << percent(level.first) << " | " << it->second.method << " | " << it->second.params
           << " |\n";
    }

  md << "\n## The scans\n\nPoints per shape (hits of the " << (scans.empty() ? 0 : scans.front().per_sensor.size())
     << " stations), mixed pixels, range (radii).\n\n| shape | source | level | rays | points | per station | "
        "mixed | range min / mean / max |\n|---|---|---|---|---|---|---|---|\n";
  for(const Scan_summary& s : scans)
  {
    std::string per;
    for(std::size_t n : s.per_sensor)
      per += (per.empty() ? "" : " + ") + std::to_string(n);
    md << "| " << s.shape << " | " << s.source << " | " << percent(s.level) << " | " << s.rays << " | " << s.points
       << " | " << per << " | " << s.mixed << " (" << fixed(100. * double(s.mixed) / double(s.points), 1)
       << "%) | " << fixed(s.min_range) << " / " << fixed(s.mean_range) << " / " << fixed(s.max_range) << " |\n";
  }

  for(const auto& level : by_shape)
  {
    md << "\n## Per shape, " << percent(level.first) << "\n\n| shape |";
    for(const std::string& g : groups)
      md << " " << g << " |";
    md << "\n|---|";
    for(std::size_t i = 0; i < groups.size(); ++i)
      md << "---|";
    md << "\n";
    const auto& choice = chosen.count(level.first) ? chosen.at(level.first) : std::map<std::string, Choice>();
    for(const auto& shape : level.second)
    {
      md << "| " << shape.first << " |";
      for(const std::string& g : groups)
      {
        auto c = choice.find(g);
        const Row* r = nullptr;
        if(c != choice.end() && shape.second.count(c->second.method))
          r = shape.second.at(c->second.method);
        md << " " << (r && !r->skipped ? score(r->cd, r->p2m) : std::string("-")) << " |";
      }
      md << "\n";
    }
  }
}

int check(const std::vector<Row>& rows, const std::vector<Scan_summary>& scans, double resolution)
{
  int failures = 0;
  for(const Row& r : rows)
    if(!r.skipped && (!std::isfinite(r.cd) || !std::isfinite(r.p2m) || r.output_points == 0))
    {
      std::cerr << "check: " << r.method << " on " << r.shape << ": non-finite score or no output point\n";
      ++failures;
    }
  // The scan's size: 3k-23k points per shape at resolution 1 (the area seen varies), and a few
  // percent of mixed pixels at most; else the sensor model has changed.
  for(const Scan_summary& s : scans)
  {
    const double n = double(s.points) / (resolution * resolution);
    if(!(n > 2000 && n < 40000) || !(double(s.mixed) < 0.1 * double(s.points)))
    {
      std::cerr << "check: " << s.shape << ": " << s.points << " points, " << s.mixed << " mixed: not a scan of "
                << "the protocol's size\n";
      ++failures;
    }
  }
  for(const auto& level : choose(rows))
  {
    auto noisy = level.second.find("noisy"), ours = level.second.find("default");
    if(noisy == level.second.end() || ours == level.second.end())
    {
      std::cerr << "check: " << percent(level.first) << ": the noisy and default rows are needed\n";
      ++failures;
      continue;
    }
    if(!(ours->second.cd < noisy->second.cd) || !(ours->second.p2m < noisy->second.p2m))
    {
      std::cerr << "check: " << percent(level.first) << ": the default call (" << score(ours->second.cd, ours->second.p2m)
                << ") does not improve on the noisy input (" << score(noisy->second.cd, noisy->second.p2m) << ")\n";
      ++failures;
    }
    std::cout << "check " << percent(level.first) << ": noisy " << score(noisy->second.cd, noisy->second.p2m)
              << ", default " << score(ours->second.cd, ours->second.p2m) << "\n";
  }
  return failures;
}

void write_xyz(const std::string& path, const std::vector<NS::Point_3>& points)
{
  std::ofstream out(path);
  out << std::setprecision(9);
  for(const NS::Point_3& p : points)
    out << p.x() << " " << p.y() << " " << p.z() << "\n";
  if(!out)
    throw std::runtime_error("cannot write '" + path + "'");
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
    std::cerr << "nonlocal_scanner_benchmark: " << e.what() << "\n";
    return 2;
  }
  try
  {
    const std::vector<Method> methods = read_methods(o.methods_file);
    for(const Method& m : methods)
      if(m.family == "nonlocal")
        check_nonlocal_method(m);
    const std::vector<Shape> shapes = find_shapes(o);
    if(shapes.empty())
    {
      std::cerr << "nonlocal_scanner_benchmark: no mesh found (--mesh-dir, --punet-data)\n";
      if(o.skip_if_no_data)
      {
        std::cout << "SKIP: no mesh\n";
        return 77;
      }
      return 1;
    }
    fs::create_directories(o.out);
    if(!o.save_scans.empty())
      fs::create_directories(o.save_scans);
    std::ofstream csv(o.out + "/results.csv");
    csv << "shape,level,method,group,cd_x1e4,p2m_x1e4,seconds,output_points,params,notes\n";
    std::ofstream scans_csv(o.out + "/scans.csv");
    scans_csv << "shape,source,level,rays,points,mixed,min_range,mean_range,max_range,per_station\n";
    const std::string started = utc_now();
    Timer total;
    std::vector<Row> rows;
    std::vector<Scan_summary> scans;
    for(const Shape& shape : shapes)
    {
      NS::Surface_mesh mesh = NS::read_mesh(shape.path);
      SC::normalize_to_unit_sphere(mesh);
      const SC::Ray_caster caster(mesh);
      for(double level : o.levels)
      {
        SC::Scanner_settings settings = SC::scanner_settings(level, o.resolution, SC::scan_seed(shape.name, level, o.seed));
        settings.mixed.probability = o.mixed_probability;
        const std::vector<SC::Scan_point> scan = SC::scan(caster, settings);
        if(scan.size() < 100)
          throw std::runtime_error(shape.name + ": the scan has " + std::to_string(scan.size()) + " points");
        const std::vector<NS::Point_3> noisy = SC::measured_points(scan), clean = SC::clean_hits(scan);

        Scan_summary summary;
        summary.shape = shape.name;
        summary.source = shape.source;
        summary.level = level;
        summary.rays = settings.sensors.size() * settings.pattern.rows * settings.pattern.columns;
        summary.points = scan.size();
        summary.per_sensor.assign(settings.sensors.size(), 0);
        summary.min_range = scan.front().clean_range;
        for(const SC::Scan_point& p : scan)
        {
          summary.mixed += p.mixed;
          ++summary.per_sensor[p.sensor];
          summary.min_range = (std::min)(summary.min_range, p.clean_range);
          summary.max_range = (std::max)(summary.max_range, p.clean_range);
          summary.mean_range += p.clean_range / double(scan.size());
        }
        std::string per;
        for(std::size_t n : summary.per_sensor)
          per += (per.empty() ? "" : " ") + std::to_string(n);
        scans_csv << shape.name << "," << shape.source << "," << level << "," << summary.rays << "," << summary.points
                  << "," << summary.mixed << "," << summary.min_range << "," << summary.mean_range << ","
                  << summary.max_range << "," << per << std::endl;
        scans.push_back(summary);
        if(!o.save_scans.empty())
        {
          std::string tag = percent(level);
          tag.replace(tag.size() - 1, 1, "pct"); // "0.5%" -> "0.5pct": no '%' in file names
          write_xyz(o.save_scans + "/" + shape.name + "_" + tag + "_noisy.xyz", noisy);
          write_xyz(o.save_scans + "/" + shape.name + "_" + tag + "_clean.xyz", clean);
        }

        for(const Method& m : methods)
        {
          std::vector<NS::Point_3> points = noisy;
          const Run_output run = run_method(m, points);
          Row r;
          r.shape = shape.name;
          r.level = level;
          r.method = m.name;
          r.group = group_of(m.name);
          r.params = run.params;
          r.notes = run.notes;
          r.seconds = run.seconds;
          r.skipped = run.skipped;
          r.output_points = points.size();
          if(!run.skipped && !points.empty())
          {
            r.cd = NS::chamfer_distance(clean, points);
            r.p2m = caster.mean_squared_distance(points);
          }
          csv << r.shape << "," << r.level << "," << r.method << "," << r.group << "," << std::setprecision(6)
              << r.cd * 1e4 << "," << r.p2m * 1e4 << "," << r.seconds << "," << r.output_points << ","
              << csv_field(r.params) << "," << csv_field(r.notes) << std::endl; // flushed: a stopped run keeps its rows
          rows.push_back(r);
        }
        std::cout << shape.name << " " << percent(level) << ": " << scan.size() << " points, " << summary.mixed
                  << " mixed, done (" << fixed(total.seconds(), 0) << " s)" << std::endl;
      }
    }
    write_reports(o, methods, rows, scans, started, total.seconds());
    std::cout << "wrote " << o.out << "/results.md, means.csv, results.csv, scans.csv in " << fixed(total.seconds(), 1)
              << " s\n";
    if(o.check)
    {
      const int failures = check(rows, scans, o.resolution);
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
    std::cerr << "nonlocal_scanner_benchmark: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
