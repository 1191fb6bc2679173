// Nearest-site assignment with CGAL's k-d tree (Orthogonal_k_neighbor_search, k = 1) over site
// indices; counts per TBB chunk are integers, so the probabilities do not depend on the thread count.
#include "rubble/sampling/voronoi_probabilities.hpp"

#include <CGAL/Epick_d.h>
#include <CGAL/Kd_tree.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Search_traits_d.h>
#include <CGAL/property_map.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <limits>
#include <stdexcept>

namespace rubble::sampling {

namespace {
using Kernel = CGAL::Epick_d<CGAL::Dynamic_dimension_tag>;
using Point = Kernel::Point_d;
using BaseTraits = CGAL::Search_traits_d<Kernel>;
using SiteMap = CGAL::Pointer_property_map<Point>::const_type;
using Traits = CGAL::Search_traits_adapter<std::size_t, SiteMap, BaseTraits>;
using Search = CGAL::Orthogonal_k_neighbor_search<Traits>;
using Tree = Search::Tree;
using Distance = Search::Distance;

constexpr std::uint64_t kFirstIntegrationPoint = std::uint64_t{1} << 20;

Point pointOf(const PointMatrix& a, Eigen::Index row) {
    const double* begin = a.data() + row * a.cols();  // row-major
    return Point(begin, begin + a.cols());
}
}  // namespace

VoronoiProbabilities::VoronoiProbabilities(RandomVector x, VoronoiSpace space, std::size_t integration_points)
    : x_(std::move(x)), space_(space) {
    if (integration_points < 1) throw std::invalid_argument("Voronoi probabilities need at least one integration point");
    const PointMatrix u = sobolRange(kFirstIntegrationPoint, static_cast<Eigen::Index>(integration_points),
                                     static_cast<int>(x_.size()));
    cloud_ = space_ == VoronoiSpace::unit_cube ? u : toStandardised(toPhysical(u, x_), x_);
}

PointMatrix VoronoiProbabilities::toSpace(const PointMatrix& theta) const {
    return space_ == VoronoiSpace::unit_cube ? toProbability(theta, x_) : toStandardised(theta, x_);
}

Eigen::VectorXd VoronoiProbabilities::operator()(const PointMatrix& theta) const {
    const PointMatrix sites = toSpace(theta);
    std::vector<Point> points;
    points.reserve(static_cast<std::size_t>(sites.rows()));
    for (Eigen::Index q = 0; q < sites.rows(); ++q) points.push_back(pointOf(sites, q));
    std::vector<std::size_t> indices(points.size());
    for (std::size_t q = 0; q < indices.size(); ++q) indices[q] = q;
    const SiteMap site_map(points.data());
    Tree tree(indices.begin(), indices.end(), Tree::Splitter(), Traits(site_map));
    tree.build();  // built before the parallel queries, which then only read it
    const Distance distance(site_map);

    using Counts = std::vector<std::uint64_t>;
    const Counts counts = tbb::parallel_reduce(
        tbb::blocked_range<Eigen::Index>(0, cloud_.rows(), 4096), Counts(points.size(), 0),
        [&](const tbb::blocked_range<Eigen::Index>& r, Counts c) {
            for (Eigen::Index i = r.begin(); i != r.end(); ++i) {
                const Search search(tree, pointOf(cloud_, i), 1, 0.0, true, distance);
                ++c[search.begin()->first];
            }
            return c;
        },
        [](Counts a, const Counts& b) {
            for (std::size_t q = 0; q < a.size(); ++q) a[q] += b[q];
            return a;
        });
    Eigen::VectorXd p(static_cast<Eigen::Index>(counts.size()));
    for (std::size_t q = 0; q < counts.size(); ++q)
        p(static_cast<Eigen::Index>(q)) = static_cast<double>(counts[q]) / static_cast<double>(cloud_.rows());
    return p;
}

std::vector<Eigen::Index> nearestSiteBruteForce(const PointMatrix& sites, const PointMatrix& queries) {
    std::vector<Eigen::Index> nearest(static_cast<std::size_t>(queries.rows()));
    for (Eigen::Index i = 0; i < queries.rows(); ++i) {
        double best = std::numeric_limits<double>::infinity();
        for (Eigen::Index q = 0; q < sites.rows(); ++q) {
            double d2 = 0.0;
            for (Eigen::Index j = 0; j < sites.cols(); ++j) d2 += (sites(q, j) - queries(i, j)) * (sites(q, j) - queries(i, j));
            if (d2 < best) best = d2, nearest[static_cast<std::size_t>(i)] = q;
        }
    }
    return nearest;
}

}  // namespace rubble::sampling
