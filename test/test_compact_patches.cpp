// The improved variant's compact patches (`Compact_patches`): every row decodes to the row of
// `Patches` (the same indices; the same order for radius patches, and for k-nearest patches the
// same `sorted_patch_prefix` leading members, the nearest), for k-nearest and radius patches, on a
// cloud large enough
// that some members lie more than 32767 ranks from their centre on the Hilbert curve (stored in
// the overflow) and on small clouds where none do; sequential and parallel encodings agree.
#include <CGAL/Nonlocal_smoothing/internal/compact_patches.h>
#include "random_clouds.h"
#include "test_support.h"

#include <algorithm>
#include <random>

namespace NL = CGAL::Nonlocal_smoothing::internal;

// Number of rows of `compact` that differ from those of `plain`: in their first `ordered` entries,
// or in the set of the others.
static std::size_t rows_differing(const NL::Compact_patches& compact, const NL::Patches& plain, std::size_t ordered)
{
  std::size_t wrong = 0;
  std::vector<NL::Index> buffer;
  for(std::size_t i = 0; i < plain.size(); ++i)
  {
    const NL::Patch_row row = compact.row(i, buffer);
    if(row.size() != plain.sizes[i])
    {
      ++wrong;
      continue;
    }
    const std::size_t head = (std::min)(ordered, row.size());
    std::vector<NL::Index> rest(row.begin() + head, row.end()), expected(plain.begin(i) + head, plain.end(i));
    std::sort(rest.begin(), rest.end());
    std::sort(expected.begin(), expected.end());
    if(!std::equal(row.begin(), row.begin() + head, plain.begin(i)) || rest != expected)
      ++wrong;
  }
  return wrong;
}

// Number of members whose rank differs from their centre's by more than 16 bits hold.
static std::size_t far_members(const NL::Compact_patches& compact, const NL::Patches& plain)
{
  std::size_t far = 0;
  for(std::size_t i = 0; i < plain.size(); ++i)
    for(const NL::Index* j = plain.begin(i); j != plain.end(i); ++j)
    {
      const long d = long(compact.rank[*j]) - long(compact.rank[i]);
      far += (d > 32767 || d < -32767) ? 1 : 0;
    }
  return far;
}

static void check_cloud(const std::vector<Eigen::Vector3d>& pts, unsigned int k, double radius, bool expect_far)
{
  const NL::Neighbor_index index(pts);
  NL::Patches plain;
  NL::No_progress always;
  NL_CHECK(NL::compute_patches<CGAL::Sequential_tag>(index, k, radius, always, plain));
  if(radius != 0.)
    NL::sort_patches_by_distance<CGAL::Sequential_tag>(pts, plain);
  NL::Compact_patches seq, par;
  NL_CHECK(NL::compute_compact_patches<CGAL::Sequential_tag>(pts, index, k, radius, always, seq));
  NL_CHECK(NL::compute_compact_patches<CGAL::Parallel_if_available_tag>(pts, index, k, radius, always, par));
  NL_CHECK(seq.size() == pts.size() && seq.stride == k && seq.visit_order == plain.visit_order);
  const std::size_t ordered = radius != 0. ? k : 1 + NL::sorted_patch_prefix;
  NL_CHECK(rows_differing(seq, plain, ordered) == 0);
  NL_CHECK(rows_differing(par, plain, ordered) == 0);
  // The parallel rows are the sequential ones, in the same order.
  NL_CHECK(seq.deltas == par.deltas && seq.sizes == par.sizes);
  // Exactly the far members take the overflow (the parallel run stores them in another order).
  const std::size_t far = far_members(seq, plain);
  NL_CHECK(seq.overflow.size() == far && par.overflow.size() == far);
  NL_CHECK(expect_far ? far > 0 : far == 0);
  std::size_t escaped = 0;
  for(std::int16_t d : seq.deltas)
    escaped += d == NL::Compact_patches::escape ? 1 : 0;
  NL_CHECK(escaped == far);
}

int main()
{
  // 100k points in a cube: patches near the borders of the curve's large cells reach far ranks.
  const std::vector<Eigen::Vector3d> big = random_cube_points(100000, 3);
  check_cloud(big, 24, 0., true);
  check_cloud(big, 24, 0.03, true);
  // Fewer than 32768 points: every member fits in 16 bits.
  const std::vector<Eigen::Vector3d> small = random_cube_points(2000, 5);
  check_cloud(small, 16, 0., false);
  check_cloud(small, 40, 0.15, false);
  // Fewer points than K: rows as short as the cloud.
  check_cloud(random_cube_points(5, 7), 8, 0., false);

  // A stop from the progress callback is reported.
  const NL::Neighbor_index index(small);
  NL::Compact_patches p;
  int calls = 0;
  auto stop_at_10 = [&]() { return ++calls <= 10; };
  NL_CHECK(!NL::compute_compact_patches<CGAL::Sequential_tag>(small, index, 16, 0., stop_at_10, p));
  NL_CHECK(calls == 11);
  return nonlocal_test_result();
}
