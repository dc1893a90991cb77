// The Growing When Required network (Marsland, Shapiro and Nehmzow 2002, "A
// self-organising network that grows when required", Neural Networks 15), in the form
// Parisi et al. use for gestures (HandSOM 2014, gwr-tb): nodes with weight vectors and
// habituation counters joined by ageing edges, plus a label histogram per node.
//
// One training step for an input x (docs/method.md section 3; Marsland et al., gwr-tb):
//   b, s   = the nearest and second-nearest nodes (Euclidean); edge b-s set to age 0;
//   a      = exp(-||x - w_b||)                      (activity on the raw distance);
//   if a < a_T and h_b < h_T and there is room:     insert r at (w_b + x) / 2, h_r = 1,
//            edges b-r and s-r, edge b-s removed;
//   else     w_b += eps_b h_b (x - w_b), w_n += eps_n h_n (x - w_n) for b's neighbours;
//   b's edges age by 1; b habituates with tau_b, its neighbours with tau_n;
//   edges older than max_age go, and so do nodes left without edges (2 always stay).
//
// Habituation. Marsland et al. model a node's firing counter by the habituation
// equation tau dh/dt = alpha (h_0 - h) - S with h_0 = 1 and the stimulus S = 1 while
// the node wins. Like gwr-tb, each win is one explicit Euler step of unit length with
// the rate written as tau (the paper's 1/tau) and alpha written as kappa:
//   h <- h + tau (kappa (1 - h) - 1),
// whose exact solution from h_0 = 1 is h_t = h* + (1 - h*) (1 - tau kappa)^t with the
// fixed point h* = 1 - 1/kappa (0.048 for kappa = 1.05). With kappa > 1 and
// 0 <= tau kappa <= 1 (checked) h stays in [h*, 1], inside (0, 1], and falls
// monotonically towards h*: with the defaults a node is habituated below h_T = 0.1
// after 8 wins as the best node.
//
// Scaling. The activity uses the raw distance, so a_T fixes an absolute insertion
// distance d_T = -ln a_T (0.105 for a_T = 0.9): a node is added when an input lies
// farther than d_T from a well-trained node. Scale the inputs so that d_T is a sensible
// resolution for them (features of unit-ish range for the defaults), or set a_T from a
// distance with activity_for_distance().
//
// Labels. A network made with L > 0 labels keeps L counts per node. A labelled step
// adds label_increment to the count of the sample's label at the node that represents
// the sample (the inserted node if one was inserted, else the best node) and
// multiplies the node's other counts by (1 - label_decay); the default decay 0 means
// plain counting. A node's label is the argmax of its histogram (ties to the smallest
// label), none while the histogram is all zeros.
#pragma once

#include <cmath>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "irl/rng.h"

namespace irl::gesture {

struct GwrParams {
  double activity_threshold = 0.9;     ///< a_T: insert when exp(-distance) falls below it
  double habituation_threshold = 0.1;  ///< h_T: only well-trained best nodes spawn nodes
  double eps_b = 0.1;                  ///< learning rate of the best node
  double eps_n = 0.01;                 ///< learning rate of the best node's neighbours
  double tau_b = 0.3;                  ///< habituation rate of the best node
  double tau_n = 0.1;                  ///< habituation rate of its neighbours
  double kappa = 1.05;                 ///< the habituation equation's alpha; > 1
  int max_age = 100;                   ///< edges older than this are removed
  int max_nodes = 1000;                ///< no insertion beyond this many nodes
  double label_increment = 1;          ///< added to the sample's label count
  double label_decay = 0;              ///< other counts scaled by (1 - label_decay)

  /// Throws std::invalid_argument naming the first parameter out of its range.
  void validate() const;
};

/// The activity threshold that makes `distance` the insertion distance.
inline double activity_for_distance(double distance) { return std::exp(-distance); }

/// A best-matching unit: the node nearest to an input and its Euclidean distance.
struct GwrMatch {
  int node = -1;
  double distance = 0;
};

/// What one training step did.
struct GwrStep {
  double activity = 0;  ///< exp(-distance to the best node)
  bool inserted = false;
};

/// An edge between nodes i < j.
struct GwrEdge {
  int i = 0, j = 0, age = 0;
  bool operator==(const GwrEdge&) const = default;
};

class Gwr final {
 public:
  /// The label of unlabelled samples in step().
  static constexpr int kNoLabel = -1;

  /// An empty network over `dimension`-dimensional inputs with `labels` label counts per
  /// node (0: no histograms); throws std::invalid_argument for bad sizes or parameters.
  Gwr(int dimension, int labels, const GwrParams& params = {});

  /// Forgets every node and starts with two at distinct random samples (columns).
  void initialize(const Eigen::MatrixXd& samples, Rng& rng);

  /// `epochs` passes over the samples (columns), each in a fresh random order;
  /// initialises first if the network has fewer than 2 nodes, else continues.
  void train(const Eigen::MatrixXd& samples, int epochs, Rng& rng);

  /// As train(), with one label in [0, labels) per sample feeding the histograms.
  void train(const Eigen::MatrixXd& samples, std::span<const int> labels, int epochs, Rng& rng);

  /// One training step (the algorithm above); label kNoLabel leaves histograms alone.
  GwrStep step(const Eigen::Ref<const Eigen::VectorXd>& x, int label = kNoLabel);

  /// One pass that only updates the best nodes' histograms: labels a trained network.
  void label(const Eigen::MatrixXd& samples, std::span<const int> labels);

  /// Empties every histogram.
  void clear_labels();

  /// The nearest node (the network must not be empty); no allocation.
  GwrMatch best_matching(const Eigen::Ref<const Eigen::VectorXd>& x) const;

  /// The best node's label, or if it has none the nearest labelled node's; none if no
  /// node is labelled. No allocation.
  std::optional<int> predict(const Eigen::Ref<const Eigen::VectorXd>& x) const;

  /// Mean distance of the samples (columns) to their best-matching nodes.
  double quantisation_error(const Eigen::MatrixXd& samples) const;

  /// Appends a node (for loading and tests); returns its index.
  int add_node(const Eigen::Ref<const Eigen::VectorXd>& weight, double habituation = 1);

  /// Joins nodes i and j with an edge of `age` in [0, max_age] (replacing one).
  void set_edge(int i, int j, int age);

  /// Sets a node's histogram (`labels` non-negative counts).
  void set_histogram(int node, std::span<const double> counts);

  /// The number of nodes.
  int size() const { return static_cast<int>(habituation_.size()); }
  /// The input dimension.
  int dimension() const { return dimension_; }
  /// The number of labels per histogram.
  int labels() const { return labels_; }
  /// The parameters.
  const GwrParams& params() const { return params_; }
  /// Every node's weights, one column per node.
  Eigen::Map<const Eigen::MatrixXd> weights() const;
  /// One node's weights.
  Eigen::Map<const Eigen::VectorXd> weight(int node) const;
  /// One node's habituation counter, in (0, 1].
  double habituation(int node) const { return habituation_[node]; }
  /// One node's label counts.
  std::span<const double> histogram(int node) const;
  /// One node's label: its histogram's argmax (ties to the smallest), none if empty.
  std::optional<int> node_label(int node) const;
  /// The age of edge i-j, none if there is no such edge.
  std::optional<int> edge_age(int i, int j) const;
  /// The neighbours of a node.
  std::vector<int> neighbours(int node) const;
  /// Every edge once (i < j), sorted.
  std::vector<GwrEdge> edges() const;

 private:
  struct Link {
    int node;
    int age;
  };

  std::pair<GwrMatch, GwrMatch> two_best(const double* x) const;
  double* w(int node) { return weights_.data() + static_cast<std::ptrdiff_t>(node) * dimension_; }
  const double* w(int node) const {
    return weights_.data() + static_cast<std::ptrdiff_t>(node) * dimension_;
  }
  void connect(int i, int j, int age);
  void disconnect(int i, int j);
  void count_label(int node, int label);
  void refresh_label(int node);
  void remove_node(int node);
  void check_node(int node) const;
  void check_samples(const Eigen::MatrixXd& samples, std::span<const int> labels) const;

  int dimension_;
  int labels_;
  GwrParams params_;
  std::vector<double> weights_;           // node-major: node i at [i * dim, (i + 1) * dim)
  std::vector<double> habituation_;       // h per node
  std::vector<std::vector<Link>> links_;  // adjacency, both directions
  std::vector<double> histograms_;        // node-major, labels_ per node
  std::vector<int> node_label_;           // argmax cache, kNoLabel when empty
  std::vector<int> doomed_;               // scratch for step()
};

}  // namespace irl::gesture
