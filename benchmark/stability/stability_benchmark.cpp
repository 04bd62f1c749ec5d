// The stability benchmark: how much the output of a smoother moves when its input moves by far less
// than the noise. For a few clouds (the PUNet protocol at 10k points, 1% and 2%; scanner-like
// scans), the default call CGAL::nonlocal_position_smooth_point_set<Parallel_if_available_tag>(points)
// and jet_smooth_point_set run on
//  - the input again (the run is deterministic: every change must be 0),
//  - the input plus Gaussian noise of 1e-6 radius per coordinate (fixed seed): the per-point
//    output change in units of that sigma,
//  - the input rounded to a grid of 1e-5 of its bounding-box diagonal (as a file written with
//    five significant digits): the per-point output change in units of the diagonal,
// with the p50, p99 and maximum of the changes and the fraction of points moved by more than 1e-4
// of the diagonal. Usage: nonlocal_stability_benchmark --help
#include "method_spec.h"
#include "report_format.h"
#include "resources.h"
#include "scanner_protocol.h"

#include <CGAL/Nonlocal_smoothing/support/metrics.h>
#include <CGAL/Nonlocal_smoothing/support/punet_protocol.h>
#include <CGAL/Nonlocal_smoothing/support/smoothing_options.h>
#include <CGAL/jet_smooth_point_set.h>
#include <CGAL/Nonlocal_smoothing/support/compiled_pipelines.h>
#include <CGAL/version.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace NS = CGAL::Nonlocal_smoothing::support;
namespace SC = nonlocal_benchmark::scanner;
namespace fs = std::filesystem;
using namespace nonlocal_benchmark;
using NS::Point_3;

namespace {

struct Options
{
  std::string mesh_dir = NONLOCAL_MESH_DIR;
  std::string punet_data = NONLOCAL_PUNET_DATA_DIR;
  std::vector<std::string> punet_shapes = {"bunny", "cad", "chinese_lion"};
  std::vector<double> punet_levels = {0.01, 0.02};
  std::vector<std::string> scanner_shapes = {"fandisk_large", "armadillo"};
  double scanner_level = 0.01;
  double resolution = 1;
  std::vector<unsigned int> jet_k = {20, 100};
  double perturbation = 1e-6; // of the radius
  double rounding = 1e-5;     // of the bounding-box diagonal
  double moved = 1e-4;        // of the bounding-box diagonal
  std::string out = "stability_results";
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
      ("mesh-dir", po::value<std::string>()->value_name("DIR"), "CGAL's meshes, NAME.off (the scanner-like clouds)")
      ("punet-data", po::value<std::string>()->value_name("DIR"),
       "PUNet layout: pointclouds/10000_poisson/NAME.xyz (default: the archive unpacked at configure time)")
      ("punet-shapes", po::value<std::string>()->value_name("A,B,..|none"), "default bunny,cad,chinese_lion")
      ("punet-levels", po::value<std::string>()->value_name("L1,.."), "Gaussian noise, fraction of the radius "
                                                                       "(default 0.01,0.02)")
      ("scanner-shapes", po::value<std::string>()->value_name("A,B,..|none"),
       "CGAL meshes scanned as in the scanner-like benchmark (default fandisk_large,armadillo)")
      ("scanner-level", po::value<std::string>()->value_name("L"), "their range noise (default 0.01)")
      ("resolution", po::value<std::string>()->value_name("F"), "of the scans (default 1)")
      ("jet-k", po::value<std::string>()->value_name("K1,.."), "jet_smooth_point_set's K (default 20,100)")
      ("perturbation", po::value<std::string>()->value_name("E"), "sigma per coordinate, of the radius (default 1e-6)")
      ("rounding", po::value<std::string>()->value_name("H"), "grid step, of the bbox diagonal (default 1e-5)")
      ("moved", po::value<std::string>()->value_name("T"), "a point moved by more than T diagonals counts (default 1e-4)")
      ("out", po::value<std::string>()->value_name("DIR"), "output: results.csv, results.md (default ./stability_results)")
      ("seed", po::value<std::string>()->value_name("S"), "base seed of the noise and the perturbation (default 1)")
      ("check", "fail unless every figure is finite and the repeated runs give the same output")
      ("skip-if-no-data", "exit with code 77 (a skipped test) when no cloud can be made")
      ("quick", "--punet-shapes cad --punet-levels 0.02 --scanner-shapes fandisk_large --resolution 0.5 "
                "--jet-k 20 --check (the CI test)")
      ("help,h", "this help");
    return d;
  }();
  return all;
}

std::vector<std::string> list_of(const std::string& v) { return v == "none" ? std::vector<std::string>() : split(v, ','); }

Options parse(int argc, char** argv)
{
  Options o;
  o.command_line = command_line_of(argc, argv);
  const NS::Command_line command_line =
    NS::parse_command_line(std::vector<std::string>(argv + 1, argv + argc), all_options());
  if(!command_line.positional.empty())
    throw NS::Option_error("unexpected argument '" + command_line.positional.front() + "' (see --help)");
  for(const NS::Command_line::Option& option : command_line.others)
  {
    const std::string& a = option.name;
    const std::string& v = option.value;
    const auto positive = [&](const std::string& text) { return NS::parse_number(option.written, text, 0, false); };
    if(a == "help")
    {
      std::cout << "nonlocal_stability_benchmark [options]\n" << all_options();
      std::exit(0);
    }
    else if(a == "mesh-dir") o.mesh_dir = v;
    else if(a == "punet-data") o.punet_data = v;
    else if(a == "punet-shapes") o.punet_shapes = list_of(v);
    else if(a == "punet-levels")
    {
      o.punet_levels.clear();
      for(const std::string& item : split(v, ','))
        o.punet_levels.push_back(NS::parse_number(option.written, item, 0, true));
    }
    else if(a == "scanner-shapes") o.scanner_shapes = list_of(v);
    else if(a == "scanner-level") o.scanner_level = NS::parse_number(option.written, v, 0, true);
    else if(a == "resolution") o.resolution = positive(v);
    else if(a == "jet-k")
    {
      o.jet_k.clear();
      for(const std::string& item : split(v, ','))
        o.jet_k.push_back(unsigned(NS::parse_unsigned(option.written, item, 2, 100000)));
    }
    else if(a == "perturbation") o.perturbation = positive(v);
    else if(a == "rounding") o.rounding = positive(v);
    else if(a == "moved") o.moved = positive(v);
    else if(a == "out") o.out = v;
    else if(a == "seed") o.seed = unsigned(NS::parse_unsigned(option.written, v, 0, 0xffffffffu));
    else if(a == "check") o.check = true;
    else if(a == "skip-if-no-data") o.skip_if_no_data = true;
    else if(a == "quick")
    {
      o.punet_shapes = {"cad"};
      o.punet_levels = {0.02};
      o.scanner_shapes = {"fandisk_large"};
      o.resolution = 0.5;
      o.jet_k = {20};
      o.check = true;
    }
  }
  return o;
}

struct Cloud
{
  std::string name;
  std::vector<Point_3> points; // radius 1: the PUNet frame of the clean cloud, or the mesh's unit sphere
};

// The clouds whose data is there; a missing directory drops its clouds with a warning.
std::vector<Cloud> make_clouds(const Options& o)
{
  std::vector<Cloud> clouds;
  const std::string punet_dir = o.punet_data + "/pointclouds/10000_poisson";
  if(!o.punet_shapes.empty() && !fs::is_directory(punet_dir))
    std::cerr << "nonlocal_stability_benchmark: no PUNet clouds in '" << punet_dir << "': skipping them\n";
  else
    for(const std::string& shape : o.punet_shapes)
    {
      const std::vector<Point_3> original = NS::read_xyz_points(punet_dir + "/" + shape + ".xyz");
      const NS::Unit_sphere_frame frame = NS::unit_sphere_frame(original);
      for(double level : o.punet_levels)
      {
        Cloud c;
        c.name = shape + " 10k " + percent(level);
        for(const Point_3& p : original)
          c.points.push_back(frame.to_normalized(p));
        NS::add_gaussian_noise(c.points, level, SC::scan_seed(shape, level, o.seed));
        clouds.push_back(std::move(c));
      }
    }
  if(!o.scanner_shapes.empty() && !fs::is_directory(o.mesh_dir))
    std::cerr << "nonlocal_stability_benchmark: no CGAL meshes in '" << o.mesh_dir << "': skipping the scans\n";
  else
    for(const std::string& shape : o.scanner_shapes)
    {
      NS::Surface_mesh mesh = NS::read_mesh(o.mesh_dir + "/" + shape + ".off");
      SC::normalize_to_unit_sphere(mesh);
      const SC::Ray_caster caster(mesh);
      Cloud c;
      c.name = shape + " scan " + percent(o.scanner_level);
      c.points = SC::measured_points(SC::scan(
        caster, SC::scanner_settings(o.scanner_level, o.resolution, SC::scan_seed(shape, o.scanner_level, o.seed))));
      clouds.push_back(std::move(c));
    }
  return clouds;
}

struct Change
{
  double p50 = 0, p99 = 0, max = 0;
  double moved_fraction = 0; // of the points moved by more than Options::moved diagonals
};

// Per-point distances between two outputs of the same size, divided by `unit`.
Change change(const std::vector<Point_3>& a, const std::vector<Point_3>& b, double unit, double moved)
{
  if(a.size() != b.size() || a.empty())
    throw std::runtime_error("the outputs differ in size");
  std::vector<double> d(a.size());
  std::size_t above = 0;
  for(std::size_t i = 0; i < a.size(); ++i)
  {
    const double distance = std::sqrt(CGAL::squared_distance(a[i], b[i]));
    above += distance > moved;
    d[i] = distance / unit;
  }
  Change c;
  c.p50 = NS::percentile(d, 0.5);
  c.p99 = NS::percentile(d, 0.99);
  c.max = *std::max_element(d.begin(), d.end());
  c.moved_fraction = double(above) / double(a.size());
  return c;
}

// A smoother and, for ours, the discrete choices a run makes from the whole cloud (K, peer window,
// wide patch): when they are the same for the input and its perturbation, an output change comes
// from the per-point steps, not from a global switch.
struct Smoother
{
  std::string name;
  std::function<std::string(std::vector<Point_3>&)> run;
};

std::vector<Smoother> smoothers(const Options& o)
{
  std::vector<Smoother> s;
  s.push_back({"default", [](std::vector<Point_3>& points) {
                 const CGAL::Nonlocal_smoothing::Statistics st =
                   CGAL::nonlocal_position_smooth_point_set<CGAL::Parallel_if_available_tag>(points);
                 std::ostringstream choices;
                 choices << "K=" << st.number_of_neighbors << " window=" << st.peer_window_size
                         << " wide=" << st.wide_fit_size;
                 return choices.str();
               }});
  for(unsigned int k : o.jet_k)
    s.push_back({"jet K=" + std::to_string(k), [k](std::vector<Point_3>& points) {
                   CGAL::jet_smooth_point_set<CGAL::Parallel_if_available_tag>(points, k);
                   return std::string();
                 }});
  return s;
}

struct Row
{
  std::string cloud, method;
  std::size_t points = 0;
  double radius = 1, diagonal = 0, seconds = 0;
  Change repeat, perturbed, rounded;   // output changes: x diagonal, x perturbation, x diagonal
  Change perturbed_input, rounded_input; // the input changes, in the same units
  std::string choices, perturbed_choices, rounded_choices; // Smoother::run's
};

// "same", or the choices of the runs that differ from those on the input.
std::string choices_change(const Row& r)
{
  if(r.choices == r.perturbed_choices && r.choices == r.rounded_choices)
    return r.choices.empty() ? "-" : "same";
  std::string s = "input " + r.choices;
  if(r.perturbed_choices != r.choices)
    s += "; perturbed " + r.perturbed_choices;
  if(r.rounded_choices != r.choices)
    s += "; rounded " + r.rounded_choices;
  return s;
}

std::string three(const Change& c, int digits)
{
  return fixed(c.p50, digits) + " / " + fixed(c.p99, digits) + " / " + fixed(c.max, digits);
}

std::string scientific(double v)
{
  std::ostringstream s;
  s << std::setprecision(2) << std::scientific << v;
  return s.str();
}

std::string three_scientific(const Change& c)
{
  return scientific(c.p50) + " / " + scientific(c.p99) + " / " + scientific(c.max);
}

void write_reports(const Options& o, const std::vector<Row>& rows, const std::string& started, double seconds)
{
  std::ofstream csv(o.out + "/results.csv");
  csv << "cloud,points,method,test,unit,input_p50,input_p99,p50,p99,max,fraction_moved,seconds,choices\n";
  csv << std::setprecision(6);
  for(const Row& r : rows)
  {
    const auto line = [&](const std::string& test, const std::string& unit, const Change& in, const Change& out,
                          const std::string& choices) {
      csv << r.cloud << "," << r.points << "," << r.method << "," << test << "," << unit << "," << in.p50 << ","
          << in.p99 << "," << out.p50 << "," << out.p99 << "," << out.max << "," << out.moved_fraction << ","
          << r.seconds << "," << csv_field(choices) << "\n";
    };
    line("repeat", "diagonal", Change(), r.repeat, r.choices);
    line("perturbation", "perturbation sigma", r.perturbed_input, r.perturbed, r.perturbed_choices);
    line("rounding", "diagonal", r.rounded_input, r.rounded, r.rounded_choices);
  }

  std::ofstream md(o.out + "/results.md");
  md << "# Stability benchmark\n\nCommand: `" << o.command_line << "`  \nSeed " << o.seed << ", started " << started
     << ", " << fixed(seconds, 0) << " s; load average at the end " << load_average() << ", CGAL " << CGAL_VERSION_STR
     << ".\n\n"
     << "Each cloud is smoothed as given, again (a repeat: 0 if the run is deterministic), after adding Gaussian "
     << "noise of sigma = " << o.perturbation << " radius per coordinate (fixed seed), and after rounding its "
     << "coordinates to a grid of " << o.rounding << " of its bounding-box diagonal. The figures are the p50 / "
     << "p99 / max over the points of the distance between the output point and the output point of the "
     << "cloud as given: in units of the perturbation's sigma for the perturbation (the input points move by "
     << "1.54 sigma at the median: a smoother that passes the perturbation through gives ~1.5 / 3.4 / 5), in "
     << "units of the diagonal for the rounding; \"moved\" is the fraction of the points whose output moved by "
     << "more than " << o.moved << " diagonal. `default` is "
     << "`CGAL::nonlocal_position_smooth_point_set<CGAL::Parallel_if_available_tag>(points)`, `jet K=k` is "
     << "`CGAL::jet_smooth_point_set<CGAL::Parallel_if_available_tag>(points, k)`. \"Global choices\": "
     << "whether the default call's discrete choices from the whole cloud (K, peer window, wide patch; its "
     << "Statistics) were the same on the three inputs.\n\n"
     << "| cloud | points | method | perturbation: p50 / p99 / max (x sigma) | moved | rounding: p50 / p99 / max "
        "(x diagonal) | moved | repeat: max (x diagonal) | global choices | seconds |\n"
        "|---|---|---|---|---|---|---|---|---|---|\n";
  for(const Row& r : rows)
    md << "| " << r.cloud << " | " << r.points << " | " << r.method << " | " << three(r.perturbed, 2) << " | "
       << fixed(100 * r.perturbed.moved_fraction, 2) << "% | " << three_scientific(r.rounded) << " | "
       << fixed(100 * r.rounded.moved_fraction, 2) << "% | " << scientific(r.repeat.max) << " | "
       << choices_change(r) << " | " << fixed(r.seconds, 2) << " |\n";
  md << "\nThe inputs' own changes: perturbation p50 / p99 "
     << (rows.empty() ? "-" : fixed(rows.front().perturbed_input.p50) + " / " + fixed(rows.front().perturbed_input.p99))
     << " sigma; rounding p99 "
     << (rows.empty() ? "-" : scientific(rows.front().rounded_input.p99)) << " diagonal (first cloud).\n";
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
    std::cerr << "nonlocal_stability_benchmark: " << e.what() << "\n";
    return 2;
  }
  try
  {
    const std::vector<Cloud> clouds = make_clouds(o);
    if(clouds.empty())
    {
      std::cerr << "nonlocal_stability_benchmark: no cloud (--punet-data, --mesh-dir)\n";
      if(o.skip_if_no_data)
      {
        std::cout << "SKIP: no data\n";
        return 77;
      }
      return 1;
    }
    fs::create_directories(o.out);
    const std::string started = utc_now();
    Timer total;
    std::vector<Row> rows;
    int failures = 0;
    for(std::size_t c = 0; c < clouds.size(); ++c)
    {
      const Cloud& cloud = clouds[c];
      const double radius = NS::unit_sphere_frame(cloud.points).radius;
      const double diagonal = NS::bounding_box_diagonal(cloud.points);
      const double sigma = o.perturbation * radius, step = o.rounding * diagonal, moved = o.moved * diagonal;
      std::vector<Point_3> perturbed = cloud.points, rounded;
      NS::add_gaussian_noise(perturbed, sigma, SC::scan_seed(cloud.name, o.perturbation, o.seed + 1));
      for(const Point_3& p : cloud.points)
        rounded.emplace_back(std::round(p.x() / step) * step, std::round(p.y() / step) * step,
                             std::round(p.z() / step) * step);
      for(const Smoother& s : smoothers(o))
      {
        Row r;
        r.cloud = cloud.name;
        r.method = s.name;
        r.points = cloud.points.size();
        r.radius = radius;
        r.diagonal = diagonal;
        std::vector<Point_3> base = cloud.points, again = cloud.points, from_perturbed = perturbed,
                             from_rounded = rounded;
        Timer timer;
        r.choices = s.run(base);
        r.seconds = timer.seconds();
        const std::string repeat_choices = s.run(again);
        r.perturbed_choices = s.run(from_perturbed);
        r.rounded_choices = s.run(from_rounded);
        r.repeat = change(base, again, diagonal, moved);
        r.perturbed = change(base, from_perturbed, sigma, moved);
        r.rounded = change(base, from_rounded, diagonal, moved);
        r.perturbed_input = change(cloud.points, perturbed, sigma, moved);
        r.rounded_input = change(cloud.points, rounded, diagonal, moved);
        for(const Change* x : {&r.repeat, &r.perturbed, &r.rounded})
          if(!std::isfinite(x->p50) || !std::isfinite(x->p99) || !std::isfinite(x->max))
          {
            std::cerr << "check: " << r.cloud << ", " << r.method << ": a non-finite change\n";
            ++failures;
          }
        if(r.repeat.max != 0 || repeat_choices != r.choices)
        {
          std::cerr << "check: " << r.cloud << ", " << r.method << ": two runs on the same input differ by "
                    << r.repeat.max << " diagonal\n";
          ++failures;
        }
        std::cout << r.cloud << ", " << r.method << ": perturbation p50/p99/max " << three(r.perturbed, 2)
                  << " sigma, rounding " << three_scientific(r.rounded) << " diagonal, moved "
                  << fixed(100 * r.rounded.moved_fraction, 2) << "% (" << fixed(total.seconds(), 0) << " s)"
                  << std::endl;
        rows.push_back(r);
      }
    }
    write_reports(o, rows, started, total.seconds());
    std::cout << "wrote " << o.out << "/results.md, results.csv in " << fixed(total.seconds(), 1) << " s\n";
    if(o.check)
    {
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
    std::cerr << "nonlocal_stability_benchmark: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
