// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

// check_example_output INPUT OUTPUT [--same-labels]: checks what an example wrote, without ground
// truth. The output holds the input's points, in their order, smoothed:
// - as many points as the input;
// - the surface is smoother: the median RMS distance of a point's 16 nearest points to their
//   best-fit plane (the local roughness, about the noise sigma on a noisy sheet) at most half the
//   input's; 1% noise on a 3,000-point fandisk gives a ratio near 0.3 with either variant;
// - the points stay on their surface: across the plane of its input's 16 nearest points, 99% of
//   them move by at most 5 times the input's roughness and none by more than 10; moves along the
//   surface are free. A point's move across the surface is about its noise, whose normal part
//   exceeds 2.6 sigma for 1% of the points, and the roughness reads about 0.9 sigma on 16 points:
//   2.9 roughnesses. Edges and corners move their points more, and the paper's variant overshoots
//   (its p99 is 4.0 on the example's cloud, the default call's 2.9); a point thrown off its surface
//   moves by many sigmas;
// - with --same-labels, the integer property `label` holds the input's values in the same order
//   (the Point_set_3 example keeps every property of its input).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/Search_traits_3.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef CGAL::Point_set_3<Point> Point_set;
typedef CGAL::Search_traits_3<Kernel> Traits;
typedef CGAL::Orthogonal_k_neighbor_search<Traits> Neighbor_search;

namespace {

double median(std::vector<double> v)
{
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// The best-fit plane of each point's 16 nearest points: its normal and the RMS distance of the 16 to it.
struct Local_plane
{
  Eigen::Vector3d normal;
  double rms = 0;
};

std::vector<Local_plane> local_planes(const Point_set& points)
{
  const std::vector<Point> pts(points.points().begin(), points.points().end());
  Neighbor_search::Tree tree(pts.begin(), pts.end());
  std::vector<Local_plane> planes;
  for(const Point& p : pts)
  {
    Eigen::Matrix<double, 16, 3> x;
    int row = 0;
    for(const auto& n : Neighbor_search(tree, p, 16))
      x.row(row++) << n.first.x(), n.first.y(), n.first.z();
    const Eigen::Matrix<double, 16, 3> centred = x.rowwise() - x.colwise().mean();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> pca(centred.transpose() * centred / 16.);
    planes.push_back({ pca.eigenvectors().col(0), std::sqrt(std::max(pca.eigenvalues()(0), 0.)) });
  }
  return planes;
}

// The local roughness: the median of the planes' RMS distances, about the noise sigma on a noisy sheet.
double local_roughness(const std::vector<Local_plane>& planes)
{
  std::vector<double> rms;
  for(const Local_plane& plane : planes)
    rms.push_back(plane.rms);
  return median(rms);
}

bool fail(const std::string& why)
{
  std::cerr << "check_example_output: " << why << std::endl;
  return false;
}

bool same_labels(const Point_set& input, const Point_set& output)
{
  const auto in = input.property_map<int>("label");
  const auto out = output.property_map<int>("label");
  if(!in.second)
    return fail("the input has no integer property 'label'");
  if(!out.second)
    return fail("the output lost the integer property 'label'");
  for(std::size_t i = 0; i < input.size(); ++i)
    if(in.first[*(input.begin() + i)] != out.first[*(output.begin() + i)])
      return fail("label of point " + std::to_string(i) + " changed");
  return true;
}

bool check(const Point_set& input, const Point_set& output, bool labels)
{
  if(output.size() != input.size())
    return fail("the output has " + std::to_string(output.size()) + " points, the input " +
                std::to_string(input.size()));
  if(input.size() < 16)
    return fail("too few points to measure a roughness");
  const std::vector<Local_plane> planes = local_planes(input);
  const double before = local_roughness(planes), after = local_roughness(local_planes(output));
  // The moves across the input's local plane (a move along the surface does not leave it).
  std::vector<double> moves(input.size());
  for(std::size_t i = 0; i < input.size(); ++i)
  {
    const auto d = output.point(*(output.begin() + i)) - input.point(*(input.begin() + i));
    moves[i] = std::abs(planes[i].normal.dot(Eigen::Vector3d(d.x(), d.y(), d.z()))) / before;
  }
  std::sort(moves.begin(), moves.end());
  const double p99 = moves[std::size_t(0.99 * double(moves.size() - 1))], largest = moves.back();
  std::cout << input.size() << " points; local roughness " << before << " -> " << after << " (ratio "
            << after / before << "); moves across the input's planes, in input roughnesses: p99 " << p99 << ", largest " << largest
            << std::endl;
  if(!(after <= 0.5 * before))
    return fail("the output is not smoother than half the input's roughness");
  if(!(p99 <= 5.) || !(largest <= 10.))
    return fail("points left their surface (p99 move above 5 input roughnesses or a move above 10)");
  return !labels || same_labels(input, output);
}

} // namespace

int main(int argc, char** argv)
{
  const bool labels = argc == 4 && std::string(argv[3]) == "--same-labels";
  if(argc != 3 && !labels)
  {
    std::cerr << "usage: check_example_output INPUT OUTPUT [--same-labels]" << std::endl;
    return 2;
  }
  Point_set input, output;
  if(!CGAL::IO::read_point_set(argv[1], input) || input.empty())
    return fail(std::string("cannot read points from ") + argv[1]) ? 0 : EXIT_FAILURE;
  if(!CGAL::IO::read_point_set(argv[2], output))
    return fail(std::string("cannot read points from ") + argv[2]) ? 0 : EXIT_FAILURE;
  return check(input, output, labels) ? EXIT_SUCCESS : EXIT_FAILURE;
}
