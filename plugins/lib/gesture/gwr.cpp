// The Growing When Required network (Marsland, Shapiro and Nehmzow 2002); the
// algorithm, the habituation equation and the label rule are in gwr.h.
#include "gwr.h"

#include "irl/portable_math.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace irl::gesture {

namespace {

double squared_distance(const double* a, const double* b, int n) {
  return (Eigen::Map<const Eigen::VectorXd>(a, n) - Eigen::Map<const Eigen::VectorXd>(b, n))
      .squaredNorm();
}

// One Euler step of the habituation equation (gwr.h).
double habituate(double h, double tau, double kappa) { return h + tau * (kappa * (1 - h) - 1); }

void require_in(const char* name, double value, double lo, double hi) {
  if (!(lo <= value && value <= hi))
    throw std::invalid_argument(
        fmt::format("GWR parameter {} must be in [{}, {}], got {}", name, lo, hi, value));
}

}  // namespace

void GwrParams::validate() const {
  if (!(activity_threshold > 0 && activity_threshold <= 1))
    throw std::invalid_argument(fmt::format(
        "GWR parameter activity_threshold must be in (0, 1], got {}", activity_threshold));
  if (!(habituation_threshold > 0 && habituation_threshold <= 1))
    throw std::invalid_argument(fmt::format(
        "GWR parameter habituation_threshold must be in (0, 1], got {}", habituation_threshold));
  require_in("eps_b", eps_b, 0, 1);
  require_in("eps_n", eps_n, 0, 1);
  // kappa > 1 keeps the fixed point 1 - 1/kappa above 0; tau kappa <= 1 keeps each step
  // from overshooting it, so h never leaves (0, 1].
  if (!(kappa > 1 && std::isfinite(kappa)))
    throw std::invalid_argument(fmt::format("GWR parameter kappa must be > 1, got {}", kappa));
  require_in("tau_b", tau_b, 0, 1 / kappa);
  require_in("tau_n", tau_n, 0, 1 / kappa);
  if (max_age < 1)
    throw std::invalid_argument(fmt::format("GWR parameter max_age must be >= 1, got {}", max_age));
  if (max_nodes < 2)
    throw std::invalid_argument(
        fmt::format("GWR parameter max_nodes must be >= 2, got {}", max_nodes));
  if (!(label_increment > 0 && std::isfinite(label_increment)))
    throw std::invalid_argument(
        fmt::format("GWR parameter label_increment must be > 0, got {}", label_increment));
  require_in("label_decay", label_decay, 0, 1);
}

Gwr::Gwr(int dimension, int labels, const GwrParams& params)
    : dimension_(dimension), labels_(labels), params_(params) {
  if (dimension < 1)
    throw std::invalid_argument(fmt::format("GWR dimension must be >= 1, got {}", dimension));
  if (labels < 0)
    throw std::invalid_argument(fmt::format("GWR label count must be >= 0, got {}", labels));
  params_.validate();
}

void Gwr::initialize(const Eigen::MatrixXd& samples, Rng& rng) {
  check_samples(samples, {});
  weights_.clear();
  habituation_.clear();
  links_.clear();
  histograms_.clear();
  node_label_.clear();
  const auto n = static_cast<std::uint32_t>(samples.cols());
  const std::uint32_t first = rng.below(n);
  const std::uint32_t second = n > 1 ? (first + 1 + rng.below(n - 1)) % n : first;
  add_node(samples.col(first));
  add_node(samples.col(second));
}

void Gwr::train(const Eigen::MatrixXd& samples, int epochs, Rng& rng) {
  train(samples, {}, epochs, rng);
}

void Gwr::train(const Eigen::MatrixXd& samples, std::span<const int> labels, int epochs, Rng& rng) {
  check_samples(samples, labels);
  if (epochs < 0)
    throw std::invalid_argument(fmt::format("GWR epochs must be >= 0, got {}", epochs));
  if (size() < 2) initialize(samples, rng);
  std::vector<int> order(static_cast<std::size_t>(samples.cols()));
  std::iota(order.begin(), order.end(), 0);
  for (int epoch = 0; epoch < epochs; ++epoch) {
    for (std::size_t i = order.size() - 1; i > 0; --i)
      std::swap(order[i], order[rng.below(static_cast<std::uint32_t>(i + 1))]);
    for (int k : order) step(samples.col(k), labels.empty() ? kNoLabel : labels[k]);
  }
}

GwrStep Gwr::step(const Eigen::Ref<const Eigen::VectorXd>& x, int label) {
  if (x.size() != dimension_)
    throw std::invalid_argument(
        fmt::format("GWR input has dimension {}, the network {}", x.size(), dimension_));
  if (!x.allFinite()) throw std::invalid_argument("GWR input holds a NaN or infinity");
  if (size() < 2) throw std::logic_error("GWR step needs 2 nodes: initialize the network first");
  if (label != kNoLabel && (label < 0 || label >= labels_))
    throw std::invalid_argument(fmt::format("GWR label {} out of range [0, {})", label, labels_));

  const auto [best, second] = two_best(x.data());
  const int b = best.node;
  const int s = second.node;
  connect(b, s, 0);
  GwrStep result;
  result.activity = portable_exp(-best.distance);
  int represented = b;
  if (result.activity < params_.activity_threshold &&
      habituation_[b] < params_.habituation_threshold && size() < params_.max_nodes) {
    const int r = add_node(Eigen::VectorXd::Zero(dimension_));
    double* wr = w(r);
    const double* wb = w(b);
    for (int k = 0; k < dimension_; ++k) wr[k] = 0.5 * (wb[k] + x[k]);
    disconnect(b, s);
    connect(b, r, 0);
    connect(s, r, 0);
    represented = r;
    result.inserted = true;
  } else {
    double* wb = w(b);
    const double rate_b = params_.eps_b * habituation_[b];
    for (int k = 0; k < dimension_; ++k) wb[k] += rate_b * (x[k] - wb[k]);
    for (const Link& l : links_[b]) {
      double* wn = w(l.node);
      const double rate_n = params_.eps_n * habituation_[l.node];
      for (int k = 0; k < dimension_; ++k) wn[k] += rate_n * (x[k] - wn[k]);
    }
  }

  for (Link& l : links_[b]) {
    ++l.age;
    for (Link& back : links_[l.node])
      if (back.node == b) back.age = l.age;
  }
  habituation_[b] = habituate(habituation_[b], params_.tau_b, params_.kappa);
  for (const Link& l : links_[b])
    habituation_[l.node] = habituate(habituation_[l.node], params_.tau_n, params_.kappa);
  if (label != kNoLabel) count_label(represented, label);

  // Only b's edges aged, so only they can have grown too old; b itself keeps its fresh
  // edge to s or r, so only the far ends can be left isolated.
  doomed_.clear();
  for (std::size_t k = 0; k < links_[b].size();) {
    if (links_[b][k].age <= params_.max_age) {
      ++k;
      continue;
    }
    const int n = links_[b][k].node;
    disconnect(b, n);
    if (links_[n].empty()) doomed_.push_back(n);
  }
  // Descending, so that moving the last node into a freed slot never moves a doomed one.
  std::sort(doomed_.begin(), doomed_.end(), std::greater<>());
  for (int node : doomed_) {
    if (size() <= 2) break;
    remove_node(node);
  }
  return result;
}

void Gwr::label(const Eigen::MatrixXd& samples, std::span<const int> labels) {
  check_samples(samples, labels);
  if (labels.size() != static_cast<std::size_t>(samples.cols()))
    throw std::invalid_argument(fmt::format("GWR labelling needs one label per sample: {} for {}",
                                            labels.size(), samples.cols()));
  for (Eigen::Index k = 0; k < samples.cols(); ++k)
    count_label(best_matching(samples.col(k)).node, labels[static_cast<std::size_t>(k)]);
}

void Gwr::clear_labels() {
  std::fill(histograms_.begin(), histograms_.end(), 0.0);
  std::fill(node_label_.begin(), node_label_.end(), kNoLabel);
}

GwrMatch Gwr::best_matching(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  if (x.size() != dimension_)
    throw std::invalid_argument(
        fmt::format("GWR input has dimension {}, the network {}", x.size(), dimension_));
  if (size() == 0) throw std::logic_error("GWR best_matching on an empty network");
  return two_best(x.data()).first;
}

std::optional<int> Gwr::predict(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  const GwrMatch best = best_matching(x);
  if (node_label_[best.node] != kNoLabel) return node_label_[best.node];
  double nearest = std::numeric_limits<double>::infinity();
  int label = kNoLabel;
  for (int i = 0; i < size(); ++i) {
    if (node_label_[i] == kNoLabel) continue;
    const double d = squared_distance(w(i), x.data(), dimension_);
    if (d < nearest) {
      nearest = d;
      label = node_label_[i];
    }
  }
  if (label == kNoLabel) return std::nullopt;
  return label;
}

double Gwr::quantisation_error(const Eigen::MatrixXd& samples) const {
  check_samples(samples, {});
  double sum = 0;
  for (Eigen::Index k = 0; k < samples.cols(); ++k) sum += best_matching(samples.col(k)).distance;
  return sum / static_cast<double>(samples.cols());
}

int Gwr::add_node(const Eigen::Ref<const Eigen::VectorXd>& weight, double habituation) {
  if (weight.size() != dimension_)
    throw std::invalid_argument(
        fmt::format("GWR node has dimension {}, the network {}", weight.size(), dimension_));
  if (!weight.allFinite()) throw std::invalid_argument("GWR node weight holds a NaN or infinity");
  if (!(habituation > 0 && habituation <= 1))
    throw std::invalid_argument(
        fmt::format("GWR habituation must be in (0, 1], got {}", habituation));
  if (size() >= params_.max_nodes)
    throw std::invalid_argument(
        fmt::format("GWR network already has max_nodes = {} nodes", params_.max_nodes));
  weights_.insert(weights_.end(), weight.data(), weight.data() + dimension_);
  habituation_.push_back(habituation);
  links_.emplace_back();
  histograms_.resize(histograms_.size() + static_cast<std::size_t>(labels_), 0.0);
  node_label_.push_back(kNoLabel);
  return size() - 1;
}

void Gwr::set_edge(int i, int j, int age) {
  check_node(i);
  check_node(j);
  if (i == j) throw std::invalid_argument(fmt::format("GWR edge from node {} to itself", i));
  if (age < 0 || age > params_.max_age)
    throw std::invalid_argument(
        fmt::format("GWR edge age must be in [0, {}], got {}", params_.max_age, age));
  connect(i, j, age);
}

void Gwr::set_histogram(int node, std::span<const double> counts) {
  check_node(node);
  if (counts.size() != static_cast<std::size_t>(labels_))
    throw std::invalid_argument(
        fmt::format("GWR histogram has {} counts, the network {} labels", counts.size(), labels_));
  for (double c : counts)
    if (!(c >= 0 && std::isfinite(c)))
      throw std::invalid_argument(
          fmt::format("GWR label count must be finite and >= 0, got {}", c));
  std::copy(counts.begin(), counts.end(),
            histograms_.begin() + static_cast<std::ptrdiff_t>(node) * labels_);
  refresh_label(node);
}

Eigen::Map<const Eigen::MatrixXd> Gwr::weights() const {
  return {weights_.data(), dimension_, size()};
}

Eigen::Map<const Eigen::VectorXd> Gwr::weight(int node) const {
  check_node(node);
  return {w(node), dimension_};
}

std::span<const double> Gwr::histogram(int node) const {
  check_node(node);
  return {histograms_.data() + static_cast<std::ptrdiff_t>(node) * labels_,
          static_cast<std::size_t>(labels_)};
}

std::optional<int> Gwr::node_label(int node) const {
  check_node(node);
  if (node_label_[node] == kNoLabel) return std::nullopt;
  return node_label_[node];
}

std::optional<int> Gwr::edge_age(int i, int j) const {
  check_node(i);
  check_node(j);
  for (const Link& l : links_[i])
    if (l.node == j) return l.age;
  return std::nullopt;
}

std::vector<int> Gwr::neighbours(int node) const {
  check_node(node);
  std::vector<int> out;
  for (const Link& l : links_[node]) out.push_back(l.node);
  return out;
}

std::vector<GwrEdge> Gwr::edges() const {
  std::vector<GwrEdge> out;
  for (int i = 0; i < size(); ++i)
    for (const Link& l : links_[i])
      if (l.node > i) out.push_back({i, l.node, l.age});
  std::sort(out.begin(), out.end(), [](const GwrEdge& a, const GwrEdge& b) {
    return std::pair(a.i, a.j) < std::pair(b.i, b.j);
  });
  return out;
}

std::pair<GwrMatch, GwrMatch> Gwr::two_best(const double* x) const {
  double d1 = std::numeric_limits<double>::infinity();
  double d2 = d1;
  int n1 = -1;
  int n2 = -1;
  const int n = size();
  for (int i = 0; i < n; ++i) {
    const double d = squared_distance(w(i), x, dimension_);
    if (d < d1) {
      d2 = d1;
      n2 = n1;
      d1 = d;
      n1 = i;
    } else if (d < d2) {
      d2 = d;
      n2 = i;
    }
  }
  return {{n1, std::sqrt(d1)}, {n2, n2 < 0 ? 0 : std::sqrt(d2)}};
}

void Gwr::connect(int i, int j, int age) {
  for (Link& l : links_[i])
    if (l.node == j) {
      l.age = age;
      for (Link& back : links_[j])
        if (back.node == i) back.age = age;
      return;
    }
  links_[i].push_back({j, age});
  links_[j].push_back({i, age});
}

void Gwr::disconnect(int i, int j) {
  std::erase_if(links_[i], [j](const Link& l) { return l.node == j; });
  std::erase_if(links_[j], [i](const Link& l) { return l.node == i; });
}

void Gwr::count_label(int node, int label) {
  if (labels_ == 0 || label < 0 || label >= labels_)
    throw std::invalid_argument(fmt::format("GWR label {} out of range [0, {})", label, labels_));
  double* counts = histograms_.data() + static_cast<std::ptrdiff_t>(node) * labels_;
  if (params_.label_decay > 0)
    for (int l = 0; l < labels_; ++l)
      if (l != label) counts[l] *= 1 - params_.label_decay;
  counts[label] += params_.label_increment;
  refresh_label(node);
}

void Gwr::refresh_label(int node) {
  const double* counts = histograms_.data() + static_cast<std::ptrdiff_t>(node) * labels_;
  int best = kNoLabel;
  double most = 0;
  for (int l = 0; l < labels_; ++l)
    if (counts[l] > most) {
      most = counts[l];
      best = l;
    }
  node_label_[node] = best;
}

void Gwr::remove_node(int node) {
  while (!links_[node].empty()) disconnect(node, links_[node].front().node);
  const int last = size() - 1;
  if (node != last) {
    std::copy_n(w(last), dimension_, w(node));
    habituation_[node] = habituation_[last];
    std::copy_n(histograms_.begin() + static_cast<std::ptrdiff_t>(last) * labels_, labels_,
                histograms_.begin() + static_cast<std::ptrdiff_t>(node) * labels_);
    node_label_[node] = node_label_[last];
    links_[node] = std::move(links_[last]);
    for (const Link& l : links_[node])
      for (Link& back : links_[l.node])
        if (back.node == last) back.node = node;
  }
  weights_.resize(weights_.size() - static_cast<std::size_t>(dimension_));
  habituation_.pop_back();
  links_.pop_back();
  histograms_.resize(histograms_.size() - static_cast<std::size_t>(labels_));
  node_label_.pop_back();
}

void Gwr::check_node(int node) const {
  if (node < 0 || node >= size())
    throw std::out_of_range(fmt::format("GWR node {} out of range [0, {})", node, size()));
}

void Gwr::check_samples(const Eigen::MatrixXd& samples, std::span<const int> labels) const {
  if (samples.rows() != dimension_ || samples.cols() < 1)
    throw std::invalid_argument(
        fmt::format("GWR samples must be {} x n with n >= 1 (one column per sample), got {} x {}",
                    dimension_, samples.rows(), samples.cols()));
  if (!samples.allFinite()) throw std::invalid_argument("GWR samples hold a NaN or infinity");
  if (labels.empty()) return;
  if (labels.size() != static_cast<std::size_t>(samples.cols()))
    throw std::invalid_argument(fmt::format("GWR training needs one label per sample: {} for {}",
                                            labels.size(), samples.cols()));
  for (int l : labels)
    if (l < 0 || l >= labels_)
      throw std::invalid_argument(fmt::format("GWR label {} out of range [0, {})", l, labels_));
}

}  // namespace irl::gesture
