// The benchmark's calls to CGAL::nonlocal_position_smooth_point_set (own translation unit: the two
// variants' instantiations are compiled once).
#include "runners.h"
#include "resources.h"

#include <CGAL/Nonlocal_smoothing/support/smooth_with_options.h>

#include <limits>
#include <sstream>

namespace nonlocal_benchmark {

namespace NL = CGAL::Nonlocal_smoothing;
namespace NS = CGAL::Nonlocal_smoothing::support;

namespace {

// A methods-file key and the option of the shared parser it stands for, so that a value is checked,
// and an option of the other variant rejected, as on the command line.
const std::vector<std::pair<std::string, std::string> >& option_of_key()
{
  static const std::vector<std::pair<std::string, std::string> > keys = {
    {"variant", "variant"}, {"K", "neighbors"}, {"iters", "iterations"}, {"radius", "radius"},
    {"window", "peer-window"}, {"theta", "theta"}, {"scheme", "scheme"}, {"cap", "max-similar"},
    {"descriptor_frame", "descriptor-frame"}, {"sheet_fits", "sheet-fits"}, {"wide", "wide-fit-size"},
    {"move_fraction", "move-fraction"}};
  return keys;
}

// The options of a nonlocal method for a cloud of n points (cap_from_n depends on it).
NS::Smoothing_options nonlocal_options(const Method& m, std::size_t n)
{
  NS::Smoothing_options o;
  try
  {
    for(const auto& key : option_of_key())
    {
      if(!m.has(key.first) || (key.first == "K" && m.text("K", "") == "auto"))
        continue; // K=auto: the library's default K, the paper's for the cloud size
      // The cap is for large clouds only when cap_from_n says so.
      if(key.first == "cap" && double(n) < m.number("cap_from_n", 0))
        continue;
      NS::set_smoothing_option(o, key.second, key.first, m.text(key.first, ""));
    }
    if(m.has("cap_from_n") && !m.has("cap"))
      throw NS::Option_error("cap_from_n needs cap");
    NS::check_smoothing_options(o);
  }
  catch(const NS::Option_error& e)
  {
    throw std::invalid_argument("method '" + m.name + "': " + e.what());
  }
  return o;
}

} // namespace

void check_nonlocal_method(const Method& m)
{
  nonlocal_options(m, std::numeric_limits<std::size_t>::max());
}

Run_output run_nonlocal(const Method& m, std::vector<Point_3>& points)
{
  const NS::Smoothing_options o = nonlocal_options(m, points.size());
  Run_output out;
  Timer timer;
  const NL::Statistics stats = NS::smooth_with_options<CGAL::Parallel_tag>(
    points, CGAL::Identity_property_map<Point_3>(), o);
  out.seconds = timer.seconds();
  out.iterations = unsigned(stats.iterations_done);

  const bool paper = stats.variant == NL::Variant::PAPER;
  std::ostringstream p;
  p << "variant=" << NS::variant_name(stats.variant) << " K=" << stats.number_of_neighbors;
  if(paper)
    p << " theta=" << stats.similarity_threshold;
  else
  {
    p << " window=" << stats.peer_window_size << " sheet_fits=" << (stats.sheet_following_fits ? "yes" : "no");
    if(stats.wide_fit_size != 0)
      p << " wide=" << stats.wide_fit_size;
  }
  p << " iters=" << stats.iterations_done;
  if(paper)
    p << " scheme=" << (o.scheme == NL::Iteration_scheme::REUSE_FIRST_SEARCH ? 2 : 1)
      << " cap=" << o.max_similar.value_or(0)
      << " descriptor_frame=" << NS::descriptor_frame_name(o.descriptor_frame.value_or(NL::Descriptor_frame::PRINCIPAL_AXES));
  if(o.radius && *o.radius > 0)
    p << " radius=" << *o.radius;
  out.params = p.str();
  std::ostringstream notes;
  notes << (paper ? "similar patches" : "weighted peers") << " (iter 1) mean " << stats.mean_similar_patches();
  if(!stats.iterations.empty())
    notes << " min " << stats.iterations.front().min_similar_patches << " max "
          << stats.iterations.front().max_similar_patches;
  // The improved variant's own reading of the run: the noise, its risk estimate of the input's and
  // the result's mean squared distance from the surface (x1e4, to read against the P2M columns),
  // and the mean fraction of the moves.
  if(!paper)
    notes << "; noise " << stats.noise_sigma << ", estimated MSE x1e4 before "
          << 1e4 * stats.estimated_error_before * stats.estimated_error_before << " after "
          << 1e4 * stats.estimated_error_after * stats.estimated_error_after << " (full moves "
          << 1e4 * stats.estimated_error_full_moves * stats.estimated_error_full_moves << "), mean move fraction "
          << stats.move_fraction;
  out.notes = notes.str();
  return out;
}

} // namespace nonlocal_benchmark
