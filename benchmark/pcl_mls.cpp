// PCL's MovingLeastSquares smoothing, kept apart from CGAL's headers behind a plain interface.
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/surface/mls.h>

#include <array>
#include <vector>

namespace nonlocal_benchmark {

std::vector<std::array<double, 3> > pcl_mls_smooth(const std::vector<std::array<double, 3> >& in, double radius,
                                                   int order, bool orthogonal, int threads)
{
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->reserve(in.size());
  for(const auto& p : in)
    cloud->push_back(pcl::PointXYZ(float(p[0]), float(p[1]), float(p[2])));
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  pcl::MovingLeastSquares<pcl::PointXYZ, pcl::PointXYZ> mls;
  mls.setInputCloud(cloud);
  mls.setSearchMethod(tree);
  mls.setSearchRadius(radius);
  mls.setPolynomialOrder(order);
  mls.setComputeNormals(false);
  mls.setProjectionMethod(orthogonal ? pcl::MLSResult::ORTHOGONAL : pcl::MLSResult::SIMPLE);
  mls.setUpsamplingMethod(pcl::MovingLeastSquares<pcl::PointXYZ, pcl::PointXYZ>::NONE);
  mls.setNumberOfThreads(static_cast<unsigned int>(threads));
  pcl::PointCloud<pcl::PointXYZ> out;
  mls.process(out);
  std::vector<std::array<double, 3> > res;
  res.reserve(out.size());
  for(const auto& p : out)
    res.push_back({double(p.x), double(p.y), double(p.z)});
  return res;
}

} // namespace nonlocal_benchmark
