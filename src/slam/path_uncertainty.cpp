#include "slam/path_uncertainty.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>
#include <unordered_set>

#include "geometry/covariance.h"

namespace manifold::slam {

namespace {

using geometry::SE2;

// The link's covariance, its translation no more uncertain than the ceiling (eigenvalues of the
// x-y block clamped; its correlation with the rotation dropped where clamped), then floored.
Eigen::Matrix3d BoundedCovariance(const graph::Link& link, const PathUncertaintyOptions& o) {
  Eigen::Matrix3d c = link.covariance;
  if (o.ceiling_m > 0.0) {
    const double cap = o.ceiling_m + o.ceiling_per_m * link.from_T_to.translation().Norm();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(c.topLeftCorner<2, 2>());
    Eigen::Vector2d values = eig.eigenvalues();
    if (values.maxCoeff() > cap * cap) {
      values = values.cwiseMin(cap * cap);
      c.topLeftCorner<2, 2>() = eig.eigenvectors() * values.asDiagonal() * eig.eigenvectors().transpose();
      c.topRightCorner<2, 1>().setZero();
      c.bottomLeftCorner<1, 2>().setZero();
    }
  }
  const Eigen::Vector3d floor(o.floor_m * o.floor_m, o.floor_m * o.floor_m,
                              o.floor_rad * o.floor_rad);
  return c + Eigen::Matrix3d(floor.asDiagonal());
}

// The link as seen walking it: its delta and bounded covariance `c` in the frame of where it
// starts.
void Walk(const graph::Link& link, const Eigen::Matrix3d& c, bool forward, SE2* delta,
          Eigen::Matrix3d* cov) {
  if (forward) {
    *delta = link.from_T_to;
    *cov = c;
  } else {
    *delta = link.from_T_to.Inverse();
    *cov = geometry::InverseCovariance(link.from_T_to, c);
  }
}

}  // namespace

PathGraph::PathGraph(const graph::GraphData& data, const PathUncertaintyOptions& o)
    : data_(data), options_(o) {
  const auto& links = data.links();
  for (std::size_t k = 0; k < links.size(); ++k) {
    adjacent_[links[k].from].push_back({k, true});
    adjacent_[links[k].to].push_back({k, false});
  }
  bounded_.resize(links.size());
}

const PathGraph::Bounded& PathGraph::Of(std::size_t k) const {
  if (!bounded_[k]) {
    const Eigen::Matrix3d c = BoundedCovariance(data_.links()[k], options_);
    bounded_[k] = Bounded{c, c(0, 0) + c(1, 1) + options_.lever_m * options_.lever_m * c(2, 2)};
  }
  return *bounded_[k];
}

std::unordered_map<NodeId, Eigen::Matrix3d> PathGraph::Uncertainty(
    NodeId from, const std::vector<NodeId>& targets) const {
  const auto& links = data_.links();
  std::unordered_set<NodeId> wanted(targets.begin(), targets.end());
  wanted.erase(from);
  std::unordered_map<NodeId, double> cost{{from, 0.0}};
  std::unordered_map<NodeId, std::pair<NodeId, Step>> previous;
  using Entry = std::pair<double, NodeId>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  queue.push({0.0, from});
  std::unordered_set<NodeId> done;
  while (!queue.empty() && !wanted.empty()) {
    const auto [c, node] = queue.top();
    queue.pop();
    if (!done.insert(node).second) continue;
    wanted.erase(node);
    const auto adjacent = adjacent_.find(node);
    if (adjacent == adjacent_.end()) continue;
    for (const Step& s : adjacent->second) {
      const graph::Link& l = links[s.link];
      const NodeId next = s.forward ? l.to : l.from;
      const double nc = c + Of(s.link).cost;
      const auto it = cost.find(next);
      if (it != cost.end() && it->second <= nc) continue;
      cost[next] = nc;
      previous[next] = {node, s};
      queue.push({nc, next});
    }
  }
  std::unordered_map<NodeId, Eigen::Matrix3d> out;
  for (const NodeId target : targets) {
    if (target == from) {
      out[target] = Eigen::Matrix3d::Zero();
      continue;
    }
    if (done.count(target) == 0) continue;
    std::vector<Step> path;
    for (NodeId at = target; at != from;) {
      const auto& [prev, step] = previous.at(at);
      path.push_back(step);
      at = prev;
    }
    SE2 pose;
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (auto it = path.rbegin(); it != path.rend(); ++it) {
      SE2 delta;
      Eigen::Matrix3d link_cov;
      Walk(links[it->link], Of(it->link).covariance, it->forward, &delta, &link_cov);
      cov = geometry::ComposeCovariance(pose, cov, delta, link_cov);
      pose = pose * delta;
    }
    out[target] = cov;
  }
  return out;
}

std::unordered_map<NodeId, Eigen::Matrix3d> PathUncertainty(const graph::GraphData& data,
                                                            NodeId from,
                                                            const std::vector<NodeId>& targets,
                                                            const PathUncertaintyOptions& o) {
  return PathGraph(data, o).Uncertainty(from, targets);
}

}  // namespace manifold::slam
