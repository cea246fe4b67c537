#include "optimization/initialization.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/Sparse>
#include <cmath>
#include <deque>
#include <numbers>
#include <optional>

namespace manifold::optimization {
namespace {

using graph::EdgeEnds;
using graph::PoseGraph;
using Triplets = std::vector<Eigen::Triplet<double>>;
constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr int kMaxUnwrapRounds = 20;

// Breadth-first spanning tree from `root`: unwrapped angles of the reachable vertices (by
// composing the measured rotations along the tree) and which vertices were reached.
void TreeAngles(const PoseGraph& g, const std::vector<EdgeEnds>& ends, std::size_t root,
                std::vector<double>* theta, std::vector<bool>* reached) {
  const std::size_t n = g.vertices.size();
  std::vector<std::vector<std::size_t>> adjacent(n);
  for (std::size_t e = 0; e < ends.size(); ++e) {
    adjacent[ends[e].from].push_back(e);
    adjacent[ends[e].to].push_back(e);
  }
  theta->assign(n, 0.0);
  reached->assign(n, false);
  (*theta)[root] = g.vertices[root].pose.theta();
  (*reached)[root] = true;
  std::deque<std::size_t> queue{root};
  while (!queue.empty()) {
    const std::size_t v = queue.front();
    queue.pop_front();
    for (std::size_t e : adjacent[v]) {
      const bool forward = ends[e].from == v;
      const std::size_t w = forward ? ends[e].to : ends[e].from;
      if ((*reached)[w]) continue;
      const double d = g.edges[e].delta.theta();
      (*theta)[w] = (*theta)[v] + (forward ? d : -d);
      (*reached)[w] = true;
      queue.push_back(w);
    }
  }
}

// Unknown index of each vertex (-1 for the fixed and unreached ones).
std::vector<int> UnknownIndex(const std::vector<bool>& reached, std::size_t fixed, int* count) {
  std::vector<int> index(reached.size(), -1);
  *count = 0;
  for (std::size_t v = 0; v < reached.size(); ++v) {
    if (reached[v] && v != fixed) index[v] = (*count)++;
  }
  return index;
}

// Adds |x_b - M x_a - d|^2_W of one difference to the normal equations H x = g, with the
// known values of vertices without an unknown (index < 0) moved to the right-hand side.
template <int Dim>
void AddDifference(int a, int b, const Eigen::Matrix<double, Dim, 1>& known_a,
                   const Eigen::Matrix<double, Dim, 1>& known_b,
                   const Eigen::Matrix<double, Dim, Dim>& m,
                   const Eigen::Matrix<double, Dim, Dim>& w, const Eigen::Matrix<double, Dim, 1>& d,
                   Triplets* h, Eigen::VectorXd* g) {
  using Mat = Eigen::Matrix<double, Dim, Dim>;
  Eigen::Matrix<double, Dim, 1> rhs = d;
  if (a < 0) rhs += m * known_a;
  if (b < 0) rhs -= known_b;
  const int idx[2] = {a, b};
  const Mat jac[2] = {-m, Mat::Identity()};
  for (int s = 0; s < 2; ++s) {
    if (idx[s] < 0) continue;
    g->template segment<Dim>(Dim * idx[s]) += jac[s].transpose() * w * rhs;
    for (int t = 0; t < 2; ++t) {
      if (idx[t] < 0) continue;
      const Mat block = jac[s].transpose() * w * jac[t];
      for (int r = 0; r < Dim; ++r)
        for (int c = 0; c < Dim; ++c)
          h->emplace_back(Dim * idx[s] + r, Dim * idx[t] + c, block(r, c));
    }
  }
}

std::optional<Eigen::VectorXd> Solve(int size, const Triplets& h, const Eigen::VectorXd& g) {
  Eigen::SparseMatrix<double> m(size, size);
  m.setFromTriplets(h.begin(), h.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(m);
  if (solver.info() != Eigen::Success) return std::nullopt;
  Eigen::VectorXd x = solver.solve(g);
  if (solver.info() != Eigen::Success || !x.allFinite()) return std::nullopt;
  return x;
}

// What the steps share: the graph, its edge ends and covariances, and which vertices are
// unknowns (index >= 0) rather than fixed or unreached.
struct Setup {
  const PoseGraph& g;
  std::vector<EdgeEnds> ends;
  std::vector<Eigen::Matrix3d> covariance;  // per edge, information^-1
  std::vector<bool> reached;
  std::vector<int> index;
  int count = 0;

  bool Uses(std::size_t e) const { return reached[ends[e].from] && reached[ends[e].to]; }
};

// Chordal relaxation of the orientations (Carlone et al., ICRA 2015, sec. IV): with
// z_i = (cos theta_i, sin theta_i) unconstrained, each edge asks z_j = Rot(delta) z_i, which is
// linear and needs no angle unwrapping; the angles are read back with atan2.
bool ChordalAngles(const Setup& s, std::vector<double>* theta) {
  Triplets h;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(2 * s.count);
  for (std::size_t e = 0; e < s.ends.size(); ++e) {
    if (!s.Uses(e)) continue;
    const auto [i, j] = s.ends[e];
    const double ti = (*theta)[i], tj = (*theta)[j];
    AddDifference<2>(s.index[i], s.index[j], Eigen::Vector2d(std::cos(ti), std::sin(ti)),
                     Eigen::Vector2d(std::cos(tj), std::sin(tj)),
                     Eigen::Rotation2Dd(s.g.edges[e].delta.theta()).toRotationMatrix(),
                     Eigen::Matrix2d::Identity() / s.covariance[e](2, 2), Eigen::Vector2d::Zero(),
                     &h, &rhs);
  }
  const auto x = Solve(2 * s.count, h, rhs);
  if (!x) return false;
  for (std::size_t v = 0; v < theta->size(); ++v) {
    if (s.index[v] >= 0) (*theta)[v] = std::atan2((*x)(2 * s.index[v] + 1), (*x)(2 * s.index[v]));
  }
  return true;
}

// LAGO's angle step: each edge asks theta_j - theta_i = delta + 2 pi k, weighted by the
// marginal information of the rotation, with k from the current angles; repeated until k
// settles.
bool RefineAngles(const Setup& s, std::vector<double>* theta) {
  std::vector<double> k(s.ends.size(), 0.0);
  using V1 = Eigen::Matrix<double, 1, 1>;
  for (int round = 0; round < kMaxUnwrapRounds; ++round) {
    Triplets h;
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(s.count);
    bool changed = round == 0;
    for (std::size_t e = 0; e < s.ends.size(); ++e) {
      if (!s.Uses(e)) continue;
      const auto [i, j] = s.ends[e];
      const double d = s.g.edges[e].delta.theta();
      const double ke = std::round(((*theta)[j] - (*theta)[i] - d) / kTwoPi);
      changed |= ke != k[e];
      k[e] = ke;
      AddDifference<1>(s.index[i], s.index[j], V1((*theta)[i]), V1((*theta)[j]), V1::Identity(),
                       V1(1.0 / s.covariance[e](2, 2)), V1(d + kTwoPi * ke), &h, &rhs);
    }
    if (!changed) break;
    const auto x = Solve(s.count, h, rhs);
    if (!x) return false;
    for (std::size_t v = 0; v < theta->size(); ++v) {
      if (s.index[v] >= 0) (*theta)[v] = (*x)(s.index[v]);
    }
  }
  return true;
}

// Positions given the angles: p_j - p_i = R(theta_i) t_ij, weighted by the rotated marginal
// information of the translation. Starts from (and keeps, for non-unknowns) the vertex poses.
std::optional<std::vector<Eigen::Vector2d>> Positions(const Setup& s,
                                                      const std::vector<double>& theta) {
  std::vector<Eigen::Vector2d> p;
  for (const auto& v : s.g.vertices) p.emplace_back(v.pose.x(), v.pose.y());
  Triplets h;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(2 * s.count);
  for (std::size_t e = 0; e < s.ends.size(); ++e) {
    if (!s.Uses(e)) continue;
    const auto [i, j] = s.ends[e];
    const Eigen::Matrix2d rot = Eigen::Rotation2Dd(theta[i]).toRotationMatrix();
    const Eigen::Matrix2d w =
        rot * s.covariance[e].topLeftCorner<2, 2>().inverse() * rot.transpose();
    const Eigen::Vector2d t(s.g.edges[e].delta.x(), s.g.edges[e].delta.y());
    AddDifference<2>(s.index[i], s.index[j], p[i], p[j], Eigen::Matrix2d::Identity(), w, rot * t,
                     &h, &rhs);
  }
  const auto x = Solve(2 * s.count, h, rhs);
  if (!x) return std::nullopt;
  for (std::size_t v = 0; v < p.size(); ++v) {
    if (s.index[v] >= 0) p[v] = x->segment<2>(2 * s.index[v]);
  }
  return p;
}

}  // namespace

Result<std::vector<geometry::SE2>> InitializeLinear(const PoseGraph& g, std::size_t fixed) {
  if (fixed >= g.vertices.size()) return Error{"fixed vertex out of range", "InitializeLinear"};
  auto ends = graph::ResolveEdges(g);
  if (!ends.ok()) return ends.error();
  Setup s{g, std::move(*ends), {}, {}, {}, 0};
  std::vector<double> theta;
  TreeAngles(g, s.ends, fixed, &theta, &s.reached);
  s.index = UnknownIndex(s.reached, fixed, &s.count);
  if (s.count == 0) {
    std::vector<geometry::SE2> poses;
    for (const auto& v : g.vertices) poses.push_back(v.pose);
    return poses;
  }
  for (const auto& edge : g.edges) s.covariance.push_back(edge.information.inverse());
  if (!ChordalAngles(s, &theta) || !RefineAngles(s, &theta)) {
    return Error{"singular orientation system", "InitializeLinear"};
  }
  const auto p = Positions(s, theta);
  if (!p) return Error{"singular position system", "InitializeLinear"};
  std::vector<geometry::SE2> poses;
  for (std::size_t v = 0; v < p->size(); ++v) {
    poses.emplace_back((*p)[v].x(), (*p)[v].y(),
                       s.reached[v] ? theta[v] : g.vertices[v].pose.theta());
  }
  return poses;
}

}  // namespace manifold::optimization
