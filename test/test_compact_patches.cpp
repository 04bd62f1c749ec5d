// The improved variant's compact patches (`Compact_patches`): every row decodes to the row of
// `Patches` (the same indices; the same order for radius patches, and for k-nearest patches the
// same `sorted_patch_prefix` leading members, the nearest), for k-nearest and radius patches, on a
// cloud large enough that some members lie more than 32767 ranks from their centre on the Hilbert
// curve (stored in the overflow, whose coding is checked by hand first) and on small clouds where
// none do; sequential and parallel encodings agree. The loop of the last stage that reads the rows
// frees them block by block.
#include <CGAL/Nonlocal_smoothing/internal/improved/compact_patches.h>
#include "random_clouds.h"
#include "test_support.h"

#include <algorithm>
#include <atomic>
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
  NL_CHECK(seq.sizes == par.sizes && seq.uniform_size == par.uniform_size);
  // k-nearest rows all have min(K, N) members and store no sizes.
  if(radius != 0.)
    NL_CHECK(seq.sizes.size() == pts.size());
  else
    NL_CHECK(seq.sizes.empty() && seq.uniform_size == (std::min<std::size_t>)(k, pts.size()));
  std::size_t escaped = 0, same = 0;
  for(std::size_t i = 0; i < pts.size(); ++i)
  {
    const std::int16_t* s = seq.encoded_row(i);
    same += std::equal(s, s + seq.row_size(i), par.encoded_row(i)) ? 1 : 0;
    escaped += std::size_t(std::count(s, s + seq.row_size(i), NL::Compact_patches::escape));
  }
  NL_CHECK(same == pts.size());
  // A row's leading members are the first ones of the decoded row.
  std::size_t leading_right = 0;
  std::vector<NL::Index> full_buffer, leading_buffer;
  for(std::size_t i = 0; i < pts.size(); ++i)
  {
    const NL::Patch_row full = seq.row(i, full_buffer);
    bool right = true;
    for(std::size_t m : {std::size_t(0), std::size_t(1), std::size_t(5), std::size_t(k) + 3})
    {
      const NL::Patch_row head = seq.leading(i, m, leading_buffer);
      right = right && head.size() == (std::min)(m, full.size()) && std::equal(head.begin(), head.end(), full.begin());
    }
    leading_right += right ? 1 : 0;
  }
  NL_CHECK(leading_right == pts.size());
  // Exactly the far members take the overflow (the parallel run stores them in another order),
  // one to three values each; in k-nearest rows mostly one (after the sorted prefix a row follows
  // the search's order, in which a row's escaped members lie near each other on the curve; radius
  // rows are sorted by distance, which alternates between the curve's stretches).
  const std::size_t far = far_members(seq, plain);
  NL_CHECK(expect_far ? far > 0 : far == 0);
  NL_CHECK(escaped == far);
  NL_CHECK(seq.overflow.size() == par.overflow.size());
  NL_CHECK(seq.overflow.size() >= far && seq.overflow.size() <= 3 * far);
  if(expect_far && radius == 0.)
    NL_CHECK(double(seq.overflow.size()) < 1.5 * double(far));
}

// `for_each_point_releasing_rows()` visits every point once, block by block of the visit order,
// and frees each block of rows after its points (the rows a visit reads are still there); a stop
// ends it after the stopping block's points, with the later blocks kept.
template <typename ConcurrencyTag>
static void check_releasing_loop(const std::vector<Eigen::Vector3d>& pts, unsigned int k)
{
  const NL::Neighbor_index index(pts);
  NL::No_progress always;
  NL::Compact_patches reference, patches;
  NL_CHECK(NL::compute_compact_patches<CGAL::Sequential_tag>(pts, index, k, 0., always, reference));
  NL_CHECK(NL::compute_compact_patches<CGAL::Sequential_tag>(pts, index, k, 0., always, patches));
  const std::size_t n = pts.size(), rows = NL::Compact_patches::block_rows, blocks = (n + rows - 1) / rows;
  NL_CHECK(patches.delta_blocks.size() == blocks);
  std::vector<std::atomic<int> > visits(n);
  std::atomic<std::size_t> rows_intact(0), block_freed_early(0);
  auto visit = [&](NL::Index i)
  {
    ++visits[i];
    const std::size_t b = patches.rank[i] / NL::Compact_patches::block_rows;
    // Every earlier block is freed, this one and the later ones not.
    for(std::size_t c = 0; c < blocks; ++c)
      if((c < b) != (patches.delta_blocks[c] == nullptr))
        ++block_freed_early;
    std::vector<NL::Index> a, r;
    const NL::Patch_row row = patches.row(i, a), expected = reference.row(i, r);
    if(std::equal(row.begin(), row.end(), expected.begin(), expected.end()))
      ++rows_intact;
  };
  NL_CHECK(NL::for_each_point_releasing_rows<ConcurrencyTag>(patches, always, visit));
  NL_CHECK(std::all_of(visits.begin(), visits.end(), [](const std::atomic<int>& v) { return v == 1; }));
  NL_CHECK(rows_intact == n && block_freed_early == 0);
  // Everything but the visit order and the reach is freed.
  NL_CHECK(patches.delta_blocks.empty() && patches.rank.empty() && patches.sizes.empty() && patches.overflow.empty());
  NL_CHECK(patches.visit_order == reference.visit_order && patches.reach == reference.reach);

  // A stop in the second block: no later block is visited, the blocks from the second on are kept.
  if(blocks >= 3)
  {
    NL::Compact_patches stopped;
    NL_CHECK(NL::compute_compact_patches<CGAL::Sequential_tag>(pts, index, k, 0., always, stopped));
    std::atomic<std::size_t> calls(0), visited(0);
    auto stop_in_second = [&]() { return ++calls <= NL::Compact_patches::block_rows + 10; };
    auto count = [&](NL::Index) { ++visited; };
    NL_CHECK(!NL::for_each_point_releasing_rows<ConcurrencyTag>(stopped, stop_in_second, count));
    NL_CHECK(visited == NL::Compact_patches::block_rows + 10);
    NL_CHECK(stopped.delta_blocks[0] == nullptr);
    for(std::size_t c = 1; c < blocks; ++c)
      NL_CHECK(stopped.delta_blocks[c] != nullptr);
  }
}

// The escaped ranks' coding, by hand: a difference within 16 bits takes one value, the row's
// first rank and a jump beyond 16 bits (the escape value itself included) three.
static void check_escaped_rank_coding()
{
  const std::vector<NL::Index> ranks = {70000u, 70005u, 69990u, 5u, 4000000000u, 4000000000u - 32767u,
                                        4000000000u - 32767u - 32768u};
  std::vector<std::int16_t> out;
  const NL::Index* previous = nullptr;
  for(const NL::Index& r : ranks)
  {
    NL::append_escaped_rank(r, previous, out);
    previous = &r;
  }
  // 70000 = 1 * 65536 + 4464; 4000000000 = 61035 * 65536 + 10240, 61035 - 65536 = -4501.
  const std::vector<std::int16_t> expected = {-32768, 1, 4464, 5, -15, -32768, 0, 5, -32768, -4501, 10240, -32767,
                                              -32768, -4502, 10241};
  NL_CHECK(out == expected);
  NL::Escaped_rank_reader reader(out.data());
  bool same = true;
  for(NL::Index r : ranks)
    same = same && reader.next() == r;
  NL_CHECK(same);
}

int main()
{
  check_escaped_rank_coding();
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

  check_releasing_loop<CGAL::Sequential_tag>(small, 16);
  check_releasing_loop<CGAL::Parallel_if_available_tag>(big, 24);
  check_releasing_loop<CGAL::Sequential_tag>(random_cube_points(5, 7), 8);

  // A stop from the progress callback is reported.
  const NL::Neighbor_index index(small);
  NL::Compact_patches p;
  int calls = 0;
  auto stop_at_10 = [&]() { return ++calls <= 10; };
  NL_CHECK(!NL::compute_compact_patches<CGAL::Sequential_tag>(small, index, 16, 0., stop_at_10, p));
  NL_CHECK(calls == 11);
  return nonlocal_test_result();
}
