#include "geometry/mesh_index.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace graspsynth {
namespace {
constexpr int kLeafSize = 4;
}  // namespace

MeshIndex::MeshIndex(Mesh mesh) : mesh_(std::move(mesh)) {
  if (mesh_.triangles.empty()) throw std::invalid_argument("MeshIndex: empty mesh");
  const int n = static_cast<int>(mesh_.triangles.size());
  order_.resize(n);
  centroids_.resize(n);
  for (int t = 0; t < n; ++t) {
    order_[t] = t;
    const Eigen::Vector3i& tri = mesh_.triangles[t];
    centroids_[t] = (mesh_.vertices[tri[0]] + mesh_.vertices[tri[1]] + mesh_.vertices[tri[2]]) / 3.0;
  }
  nodes_.reserve(2 * n / kLeafSize + 2);
  Build(0, n);
}

int MeshIndex::Build(int begin, int end) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Eigen::AlignedBox3d box, centres;
  for (int i = begin; i < end; ++i) {
    const Eigen::Vector3i& tri = mesh_.triangles[order_[i]];
    for (int k = 0; k < 3; ++k) box.extend(mesh_.vertices[tri[k]]);
    centres.extend(centroids_[order_[i]]);
  }
  nodes_[index].box = box;
  nodes_[index].begin = begin;
  nodes_[index].end = end;
  if (end - begin <= kLeafSize) return index;
  // Median split of the centroids along the box's longest axis.
  int axis = 0;
  centres.sizes().maxCoeff(&axis);
  const int mid = (begin + end) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end, [&](int a, int b) {
    return centroids_[a][axis] < centroids_[b][axis] || (centroids_[a][axis] == centroids_[b][axis] && a < b);
  });
  const int left = Build(begin, mid);
  const int right = Build(mid, end);
  nodes_[index].left = left;
  nodes_[index].right = right;
  return index;
}

void MeshIndex::Search(int node, const Eigen::Vector3d& p, Closest* best, double* best_sq) const {
  const Node& n = nodes_[node];
  if (n.left < 0) {
    for (int i = n.begin; i < n.end; ++i) {
      const int t = order_[i];
      const Eigen::Vector3i& tri = mesh_.triangles[t];
      const Eigen::Vector3d q =
          ClosestPointOnTriangle(p, mesh_.vertices[tri[0]], mesh_.vertices[tri[1]], mesh_.vertices[tri[2]]);
      const double sq = (q - p).squaredNorm();
      if (sq < *best_sq || (sq == *best_sq && t < best->triangle)) {
        *best_sq = sq;
        best->point = q;
        best->triangle = t;
      }
    }
    return;
  }
  // Nearer child first; a child is skipped when its box is farther than the best so far.
  const double dl = nodes_[n.left].box.squaredExteriorDistance(p);
  const double dr = nodes_[n.right].box.squaredExteriorDistance(p);
  const int first = dl <= dr ? n.left : n.right, second = dl <= dr ? n.right : n.left;
  const double d_first = std::min(dl, dr), d_second = std::max(dl, dr);
  if (d_first <= *best_sq) Search(first, p, best, best_sq);
  if (d_second <= *best_sq) Search(second, p, best, best_sq);
}

MeshIndex::Closest MeshIndex::ClosestPoint(const Eigen::Vector3d& p) const {
  Closest best;
  double best_sq = std::numeric_limits<double>::infinity();
  Search(0, p, &best, &best_sq);
  best.distance = std::sqrt(best_sq);
  return best;
}

}  // namespace graspsynth
