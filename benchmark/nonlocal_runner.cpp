// The benchmark's calls to CGAL::nonlocal_position_smooth_point_set (own translation unit: the
// optional variant parameters make 8 instantiations, compiled once).
#include "runners.h"
#include "resources.h"

#include <CGAL/nonlocal_position_smooth_point_set.h>

#include <sstream>

namespace nonlocal_benchmark {

namespace NL = CGAL::Nonlocal_smoothing;
namespace NLP = CGAL::Nonlocal_smoothing::parameters;

namespace {

template <typename Enum>
bool parse_enum(const Method& m, const std::string& key,
                const std::vector<std::pair<std::string, Enum> >& names, Enum& value)
{
  const std::string v = m.text(key, "default");
  if(v == "default")
    return false;
  for(const auto& n : names)
    if(n.first == v)
    {
      value = n.second;
      return true;
    }
  std::string allowed = "default";
  for(const auto& n : names)
    allowed += "|" + n.first;
  throw std::invalid_argument("method '" + m.name + "': " + key + "=" + v + " (expected " + allowed + ")");
}

// Calls f(np) with the variant parameters that the method sets explicitly appended to np, so that
// "default" really means the library's default, whatever it is when the benchmark is built.
template <typename NP, typename F>
void with_variant(const Method& m, const NP& np, F&& f)
{
  NL::Descriptor descriptor;
  NL::Frame_orientation frame;
  NL::Update_rule update;
  const bool has_d = parse_enum<NL::Descriptor>(
    m, "descriptor", {{"rpca", NL::Descriptor::RPCA_SINGULAR_VALUES}, {"height_rings", NL::Descriptor::HEIGHT_RINGS}},
    descriptor);
  const bool has_f = parse_enum<NL::Frame_orientation>(
    m, "frame", {{"octant", NL::Frame_orientation::OCTANT_FLIPS}, {"mst", NL::Frame_orientation::MST_PROPAGATION}},
    frame);
  const bool has_u = parse_enum<NL::Update_rule>(
    m, "update", {{"canonical", NL::Update_rule::CANONICAL_MEAN}, {"normal_height", NL::Update_rule::NORMAL_HEIGHT}},
    update);
  auto with_u = [&](const auto& p) {
    if(has_u)
      f(NLP::update_rule(update, p));
    else
      f(p);
  };
  auto with_f = [&](const auto& p) {
    if(has_f)
      with_u(NLP::frame_orientation(frame, p));
    else
      with_u(p);
  };
  if(has_d)
    with_f(NLP::descriptor(descriptor, np));
  else
    with_f(np);
}

} // namespace

Run_output run_nonlocal(const Method& m, std::vector<Point_3>& points)
{
  const std::size_t n = points.size();
  const unsigned int K = resolve_K(m, "K", n, paper_number_of_neighbors(n));
  const double theta = m.number("theta", NL::default_similarity_threshold);
  const unsigned int iters = static_cast<unsigned int>(m.number("iters", 1));
  const int scheme = int(m.number("scheme", 1));
  if(scheme != 1 && scheme != 2)
    throw std::invalid_argument("method '" + m.name + "': scheme must be 1 or 2");
  std::size_t cap = std::size_t(m.number("cap", 0));
  if(double(n) < m.number("cap_from_n", 0))
    cap = 0;
  const double radius = m.number("radius", 0);

  const auto base = NLP::maximum_similar_patches(
    cap, NLP::iteration_scheme(scheme == 1 ? NL::Iteration_scheme::RECOMPUTE_SIMILAR_PATCHES
                                           : NL::Iteration_scheme::REUSE_FIRST_SEARCH,
                               NLP::number_of_neighbors(K, NLP::similarity_threshold(theta)
                                                             .number_of_iterations(iters)
                                                             .neighbor_radius(radius))));
  Run_output out;
  NL::Statistics stats;
  with_variant(m, base, [&](const auto& np) {
    Timer timer;
    stats = CGAL::nonlocal_position_smooth_point_set<CGAL::Parallel_tag>(points, np);
    out.seconds = timer.seconds();
  });
  out.iterations = iters;
  std::ostringstream p;
  p << "K=" << K << " theta=" << theta << " iters=" << iters << " scheme=" << scheme << " cap=" << cap;
  if(radius > 0)
    p << " radius=" << radius;
  p << " descriptor=" << m.text("descriptor", "default") << " frame=" << m.text("frame", "default")
    << " update=" << m.text("update", "default");
  out.params = p.str();
  std::ostringstream notes;
  notes << "similar patches (iter 1) mean " << stats.mean_similar_patches();
  if(!stats.iterations.empty())
    notes << " min " << stats.iterations.front().min_similar_patches << " max "
          << stats.iterations.front().max_similar_patches;
  out.notes = notes.str();
  return out;
}

} // namespace nonlocal_benchmark
