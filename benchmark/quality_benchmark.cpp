// Quality benchmark: CGAL::nonlocal_position_smooth_point_set side by side with its peers on points
// sampled from real meshes, with Gaussian noise; writes results.csv and results.md.
// Usage: nonlocal_quality_benchmark --help
#include "method_spec.h"
#include "protocol.h"
#include "resources.h"
#include "runners.h"

#include <CGAL/Nonlocal_smoothing/support/mesh_sampling.h>
#include <CGAL/Nonlocal_smoothing/support/metrics.h>
#include <CGAL/Nonlocal_smoothing/support/smoothing_options.h>
#include <CGAL/version.h>

#include <sys/utsname.h>
#include <unistd.h>

#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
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
  std::string mesh_dir = NONLOCAL_MESH_DIR;
  std::vector<std::string> models = {"fandisk_large", "armadillo", "bunny00", "ChineseDragon-10kv"};
  std::vector<std::size_t> sizes = {50000};
  std::vector<double> noise = {0.005, 0.01, 0.015};
  std::string methods_file = NONLOCAL_BENCHMARK_DIR "/methods.txt";
  std::vector<std::string> only;
  std::string out = "benchmark_results";
  unsigned int seed = 1;
  bool check = false;
  std::string save_model;
  double save_noise = 0.01;
  std::string command_line;
};

namespace po = boost::program_options;

const po::options_description& all_options()
{
  static const po::options_description all = [] {
    po::options_description d("Options");
    d.add_options()
      ("mesh-dir", po::value<std::string>()->value_name("DIR"),
       "ground-truth meshes (default: CGAL's data/meshes extracted at configure time)")
      ("models", po::value<std::string>()->value_name("A,B,..."),
       "mesh names in DIR (without .off) or paths (default: fandisk_large, armadillo, bunny00, "
       "ChineseDragon-10kv)")
      ("n", po::value<std::string>()->value_name("N[,N2,...]"),
       "points sampled per model (default 50000); several values = scaling run")
      ("noise", po::value<std::string>()->value_name("L1,L2,..."),
       "noise sigma as a fraction of the bounding-box diagonal (default 0.005,0.01,0.015)")
      ("methods", po::value<std::string>()->value_name("FILE"), "method list (default benchmark/methods.txt)")
      ("only", po::value<std::string>()->value_name("M1,M2,..."),
       "run only these methods of the list ('noisy' is always run)")
      ("out", po::value<std::string>()->value_name("DIR"),
       "output directory (results.csv, results.md) (default ./benchmark_results)")
      ("seed", po::value<std::string>()->value_name("S"), "base seed of sampling and noise (default 1)")
      ("save-clouds", po::value<std::string>()->value_name("MODEL:LEVEL"),
       "also write every result of that model and noise level, with its point-to-surface error, and "
       "the ground truth (MODEL_ground-truth.xyz) to OUT/clouds/ (for plot_results.py, mse10_heights.py)")
      ("check", "re-read the table: finite numbers, noisy input worse than every method")
      ("quick", "--n 3000 --models fandisk_large --noise 0.01 --check, methods_quick.txt unless --methods "
                "is given (the CI test)")
      ("help,h", "this help");
    return d;
  }();
  return all;
}

std::vector<std::size_t> parse_sizes(const std::string& option, const std::string& s)
{
  std::vector<std::size_t> out;
  for(const std::string& item : split(s, ','))
    out.push_back(std::size_t(NS::parse_unsigned(option, item, 1, 1u << 30)));
  return out;
}

std::vector<double> parse_levels(const std::string& option, const std::string& s)
{
  std::vector<double> out;
  for(const std::string& item : split(s, ','))
    out.push_back(NS::parse_number(option, item, 0, true));
  return out;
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
      std::cout << "nonlocal_quality_benchmark [options]\n" << all_options();
      std::exit(0);
    }
    else if(a == "mesh-dir") o.mesh_dir = v;
    else if(a == "models") o.models = split(v, ',');
    else if(a == "n") o.sizes = parse_sizes(option.written, v);
    else if(a == "noise") o.noise = parse_levels(option.written, v);
    else if(a == "methods") { o.methods_file = v; methods_given = true; }
    else if(a == "only") o.only = split(v, ',');
    else if(a == "out") o.out = v;
    else if(a == "seed") o.seed = unsigned(NS::parse_unsigned(option.written, v, 0, 0xffffffffu));
    else if(a == "check") o.check = true;
    else if(a == "save-clouds")
    {
      const std::size_t c = v.rfind(':');
      if(c == std::string::npos)
        throw NS::Option_error(option.written + ": expected MODEL:LEVEL, got '" + v + "'");
      o.save_model = v.substr(0, c);
      o.save_noise = NS::parse_number(option.written, v.substr(c + 1), 0, true);
    }
    else if(a == "quick")
    {
      // At its place on the command line: options after it change the quick protocol.
      o.sizes = {3000};
      o.models = {"fandisk_large"};
      o.noise = {0.01};
      o.check = true;
      quick = true;
    }
  }
  if(quick && !methods_given)
    o.methods_file = NONLOCAL_BENCHMARK_DIR "/methods_quick.txt";
  if(o.models.empty() || o.sizes.empty() || o.noise.empty())
    throw std::invalid_argument("empty model, size or noise list");
  return o;
}

std::string read_first_line_with(const std::string& file, const std::string& key)
{
  std::ifstream in(file);
  std::string line;
  while(std::getline(in, line))
    if(line.compare(0, key.size(), key) == 0)
    {
      const std::size_t c = line.find(':');
      std::string v = c == std::string::npos ? line : line.substr(c + 1);
      while(!v.empty() && v.front() == ' ')
        v.erase(v.begin());
      return v;
    }
  return "unknown";
}

std::string machine_description()
{
  utsname u;
  uname(&u);
  std::ostringstream s;
  s << read_first_line_with("/proc/cpuinfo", "model name") << ", " << std::thread::hardware_concurrency()
    << " hardware threads, " << read_first_line_with("/proc/meminfo", "MemTotal") << " RAM, " << u.sysname
    << " " << u.release << ", CGAL " << CGAL_VERSION_STR << ", " << (have_pcl() ? "PCL" : "no PCL")
#ifdef __VERSION__
    << ", g++ " << __VERSION__
#endif
    ;
  return s.str();
}

// "1-, 5- and 15-minute load averages": wall times mean little without it on a shared machine.
std::string load_average()
{
  std::ifstream in("/proc/loadavg");
  std::string one, five, fifteen;
  if(!(in >> one >> five >> fifteen))
    return "unknown";
  return one + " " + five + " " + fifteen;
}

std::string today()
{
  std::time_t t = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", std::gmtime(&t));
  return buf;
}

struct Row
{
  std::string model;
  std::size_t n = 0;
  double noise = 0;
  std::string method, family;
  std::size_t out_points = 0;
  NS::Scores scores;
  Run_output run;
  double peak_rss_mb = 0;
};

const char* csv_header =
  "model,n,noise,method,family,out_points,cd_1e5,mse10_1e3,mse10_paper_1e3,p2s_mean_1e3,p2s_p95_1e3,"
  "seconds,seconds_per_iter,peak_rss_mb,params,notes";

std::string csv_quote(const std::string& s)
{
  std::string q = "\"";
  for(char c : s)
    q += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

void write_csv_row(std::ostream& out, const Row& r)
{
  out << std::setprecision(6) << r.model << ',' << r.n << ',' << r.noise << ',' << r.method << ',' << r.family
      << ',' << r.out_points << ',';
  if(r.run.skipped)
    out << "nan,nan,nan,nan,nan,nan,nan,nan,";
  else
    out << r.scores.chamfer * 1e5 << ',' << r.scores.mse10 * 1e3 << ',' << r.scores.mse10_paper * 1e3 << ','
        << r.scores.to_surface.mean * 1e3 << ',' << r.scores.to_surface.p95 * 1e3 << ',' << r.run.seconds << ','
        << r.run.seconds / double(std::max(1u, r.run.iterations)) << ',' << r.peak_rss_mb << ',';
  out << csv_quote(r.run.params) << ',' << csv_quote(r.run.notes) << '\n';
}

void write_markdown(const Options& o, const std::vector<Row>& rows, double total_seconds,
                    const std::string& load_at_start)
{
  std::ofstream md(o.out + "/results.md");
  md << "# Quality benchmark results\n\n"
     << "- Date: " << today() << "\n- Machine: " << machine_description() << "\n- Command: `" << o.command_line
     << "`\n- Total wall time: " << std::fixed << std::setprecision(1) << total_seconds << " s\n"
     << "- Load average (1, 5, 15 min) at start: " << load_at_start << ", at end: " << load_average() << "\n"
     << "- Protocol: N points sampled uniformly by area (seed " << o.seed
     << "), centred at their centroid and scaled to unit bounding-box diagonal; Gaussian noise of "
        "sigma = level x diagonal per coordinate. Metrics in that frame: CD (x1e-5, mean squared NN distance "
        "both ways), MSE10 (x1e-3, Pointfilter's script: per result point, mean distance to its 10 nearest GT "
        "points), MSE10-paper (x1e-3, the paper's printed formula: per GT point, mean squared distance to its "
        "10 nearest result points), P2S mean / p95 (x1e-3, distance to the GT mesh). Times: wall seconds of "
        "the method alone (2 threads where the method is parallel); RSS: peak resident memory during the "
        "method (whole process, MiB).\n\n";
  std::string key;
  for(const Row& r : rows)
  {
    std::ostringstream k;
    k << r.model << r.n << r.noise;
    if(k.str() != key)
    {
      key = k.str();
      // The table's fixed notation would print 1.5% as "2%".
      md << "\n## " << r.model << ", N = " << r.n << ", noise " << std::defaultfloat << std::setprecision(6)
         << r.noise * 100 << std::fixed << "%\n\n"
         << "| method | CD | MSE10 | MSE10-paper | P2S mean | P2S p95 | s | s/iter | RSS MiB |\n"
         << "|---|---|---|---|---|---|---|---|---|\n";
    }
    md << "| " << r.method;
    if(r.run.skipped)
    {
      md << " | " << r.run.notes << " | | | | | | | |\n";
      continue;
    }
    md << std::setprecision(3) << " | " << r.scores.chamfer * 1e5 << " | " << r.scores.mse10 * 1e3 << " | "
       << r.scores.mse10_paper * 1e3 << " | " << r.scores.to_surface.mean * 1e3 << " | "
       << r.scores.to_surface.p95 * 1e3 << " | " << std::setprecision(2) << r.run.seconds << " | "
       << r.run.seconds / double(std::max(1u, r.run.iterations)) << " | " << std::setprecision(0)
       << r.peak_rss_mb << " |\n";
  }
  md << "\n## Parameters (as resolved in the last configuration)\n\n| method | family | parameters | notes |\n"
        "|---|---|---|---|\n";
  std::map<std::string, const Row*> last;
  std::vector<std::string> order;
  for(const Row& r : rows)
  {
    if(!last.count(r.method))
      order.push_back(r.method);
    last[r.method] = &r;
  }
  for(const std::string& m : order)
    md << "| " << m << " | " << last[m]->family << " | " << last[m]->run.params << " | " << last[m]->run.notes
       << " |\n";
}

// Re-reads results.csv: every run row has finite numbers and the noisy input scores worse than
// each method on CD, MSE10 and P2S mean.
bool check_results(const Options& o, std::size_t expected_rows)
{
  std::ifstream in(o.out + "/results.csv");
  if(!in || !fs::exists(o.out + "/results.md"))
  {
    std::cerr << "CHECK FAILED: results.csv or results.md missing in " << o.out << std::endl;
    return false;
  }
  std::string line;
  std::getline(in, line);
  bool ok = line == csv_header;
  if(!ok)
    std::cerr << "CHECK FAILED: unexpected CSV header" << std::endl;
  struct Parsed { std::string group, method; double v[9]; bool skipped; };
  std::vector<Parsed> rows;
  while(std::getline(in, line))
  {
    // Numbers come before the quoted fields: split the first 14 commas.
    std::vector<std::string> f;
    std::size_t pos = 0;
    for(int i = 0; i < 14; ++i)
    {
      const std::size_t c = line.find(',', pos);
      f.push_back(line.substr(pos, c - pos));
      pos = c + 1;
    }
    Parsed p;
    p.group = f[0] + "/" + f[1] + "/" + f[2];
    p.method = f[3];
    p.skipped = line.find("\"skipped") != std::string::npos;
    for(int i = 0; i < 9; ++i)
      p.v[i] = std::strtod(f[5 + i].c_str(), nullptr);
    if(!p.skipped)
      for(int i = 0; i < 9; ++i)
        if(!std::isfinite(p.v[i]))
        {
          std::cerr << "CHECK FAILED: non-finite value in row " << p.group << " " << p.method << std::endl;
          ok = false;
        }
    rows.push_back(p);
  }
  if(rows.size() != expected_rows)
  {
    std::cerr << "CHECK FAILED: " << rows.size() << " rows, expected " << expected_rows << std::endl;
    ok = false;
  }
  std::map<std::string, const Parsed*> noisy;
  for(const Parsed& p : rows)
    if(p.method == "noisy")
      noisy[p.group] = &p;
  const int metric[3] = {1, 2, 4}; // cd, mse10, p2s mean (indices in v)
  const char* metric_name[3] = {"CD", "MSE10", "P2S mean"};
  std::size_t compared = 0;
  for(const Parsed& p : rows)
  {
    if(p.method == "noisy" || p.skipped)
      continue;
    if(!noisy.count(p.group))
    {
      std::cerr << "CHECK FAILED: no noisy row for " << p.group << std::endl;
      ok = false;
      continue;
    }
    for(int j = 0; j < 3; ++j)
      if(!(p.v[metric[j]] < noisy[p.group]->v[metric[j]]))
      {
        std::cerr << "CHECK FAILED: " << p.method << " is not better than the noisy input on "
                  << metric_name[j] << " (" << p.v[metric[j]] << " vs " << noisy[p.group]->v[metric[j]]
                  << ") for " << p.group << std::endl;
        ok = false;
      }
    ++compared;
  }
  if(compared == 0)
  {
    std::cerr << "CHECK FAILED: no smoother was run" << std::endl;
    ok = false;
  }
  std::cout << (ok ? "CHECK PASSED: " : "CHECK FAILED: ") << rows.size() << " rows, " << compared
            << " smoother results compared with the noisy input" << std::endl;
  return ok;
}

void save_cloud(const std::string& path, const std::vector<Point_3>& points, const std::vector<double>& error)
{
  std::ofstream out(path);
  out << std::setprecision(9);
  for(std::size_t i = 0; i < points.size(); ++i)
    out << points[i].x() << ' ' << points[i].y() << ' ' << points[i].z() << ' ' << error[i] << '\n';
}

} // namespace

int main(int argc, char** argv)
{
  try
  {
    const Options o = parse(argc, argv);
    std::vector<Method> methods = read_methods(o.methods_file);
    if(!o.only.empty())
    {
      std::vector<Method> kept;
      for(const Method& m : methods)
        if(m.family == "noisy" || std::find(o.only.begin(), o.only.end(), m.name) != o.only.end())
          kept.push_back(m);
      methods = kept;
    }
    if(methods.empty() || methods.front().family != "noisy")
      throw std::invalid_argument("the first method of the list must be the noisy input (family noisy)");
    for(const Method& m : methods)
      if(m.family == "nonlocal")
        check_nonlocal_method(m);
    fs::create_directories(o.out);
    if(!o.save_model.empty())
      fs::create_directories(o.out + "/clouds");
    std::ofstream csv(o.out + "/results.csv");
    csv << csv_header << '\n';
    std::vector<Row> rows;
    Timer total;
    const std::string load_at_start = load_average();
    if(!reset_peak_rss())
      std::cerr << "note: /proc/self/clear_refs unavailable, RSS is the process peak so far" << std::endl;

    for(const std::string& model : o.models)
    {
      const std::string name = model_name(model);
      const NS::Surface_mesh original_mesh = NS::read_mesh(model_path(o.mesh_dir, model));
      for(std::size_t n : o.sizes)
      {
        NS::Surface_mesh mesh = original_mesh;
        const std::vector<Point_3> gt = ground_truth(mesh, n, o.seed);
        for(std::size_t li = 0; li < o.noise.size(); ++li)
        {
          const double level = o.noise[li];
          const std::vector<Point_3> noisy = noisy_copy(gt, level, o.seed);
          const bool save = !o.save_model.empty() && o.save_model == name && std::abs(level - o.save_noise) < 1e-12;
          if(save) // the ground truth too, in the same frame and order as the noisy cloud (error 0)
            save_cloud(o.out + "/clouds/" + name + "_ground-truth.xyz", gt, std::vector<double>(gt.size(), 0.));
          for(const Method& m : methods)
          {
            Row r;
            r.model = name;
            r.n = n;
            r.noise = level;
            r.method = m.name;
            r.family = m.family;
            std::vector<Point_3> points = noisy;
            reset_peak_rss();
            r.run = run_method(m, points);
            r.peak_rss_mb = peak_rss_mb();
            r.out_points = points.size();
            if(!r.run.skipped)
            {
              if(points.empty())
                throw std::runtime_error(m.name + " returned no point");
              r.scores = NS::evaluate(gt, mesh, points);
              if(save)
                save_cloud(o.out + "/clouds/" + name + "_" + m.name + ".xyz", points,
                           NS::point_to_surface_distances(mesh, points));
            }
            write_csv_row(csv, r);
            csv.flush();
            std::cout << std::setprecision(4) << name << " N=" << n << " noise=" << level << " " << std::setw(22)
                      << std::left << m.name << std::right;
            if(r.run.skipped)
              std::cout << " " << r.run.notes << std::endl;
            else
              std::cout << " CD " << r.scores.chamfer * 1e5 << " MSE10 " << r.scores.mse10 * 1e3 << " P2S "
                        << r.scores.to_surface.mean * 1e3 << " " << r.run.seconds << " s" << std::endl;
            rows.push_back(r);
          }
        }
      }
    }
    csv.close();
    write_markdown(o, rows, total.seconds(), load_at_start);
    std::cout << "wrote " << o.out << "/results.csv and results.md (" << total.seconds() << " s)" << std::endl;
    if(o.check && !check_results(o, rows.size()))
      return 1;
    return 0;
  }
  catch(const std::exception& e)
  {
    std::cerr << "nonlocal_quality_benchmark: " << e.what() << std::endl;
    return 2;
  }
}
