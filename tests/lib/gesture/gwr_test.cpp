// The Growing When Required network (Marsland, Shapiro and Nehmzow 2002): growth and
// coverage on known distributions, the habituation equation step by step, edge ageing,
// the node limit, label histograms, saving and loading.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "gwr.h"
#include "gwr_file.h"
#include "irl/hash.h"
#include "irl/rng.h"
#include "test_support.h"

namespace irl::gesture {
namespace {

using ::testing::HasSubstr;

double gaussian(Rng& rng) {
  const double u = 1 - rng.uniform();  // in (0, 1]: log is finite
  return std::sqrt(-2 * std::log(u)) * std::cos(2 * std::numbers::pi * rng.uniform());
}

// `per_blob` samples around each centre (columns of `centres`), columns shuffled by
// blob order only; labels[k] is the blob of sample k.
Eigen::MatrixXd blobs(const Eigen::MatrixXd& centres, int per_blob, double sigma, Rng& rng,
                      std::vector<int>* labels = nullptr) {
  Eigen::MatrixXd x(centres.rows(), centres.cols() * per_blob);
  for (Eigen::Index c = 0; c < centres.cols(); ++c)
    for (int k = 0; k < per_blob; ++k) {
      for (Eigen::Index d = 0; d < centres.rows(); ++d)
        x(d, c * per_blob + k) = centres(d, c) + sigma * gaussian(rng);
      if (labels) labels->push_back(static_cast<int>(c));
    }
  return x;
}

Eigen::MatrixXd four_centres_3d() {
  Eigen::MatrixXd c(3, 4);
  c << 0, 1, 0, 1,  //
      0, 0, 1, 1,   //
      0, 0, 0, 1;
  return c;
}

int node_at(const Gwr& net, const Eigen::VectorXd& point) {
  for (int i = 0; i < net.size(); ++i)
    if (net.weight(i) == point) return i;
  return -1;
}

TEST(GwrGrowth, GrowsFromTwoNodesAndCoversFourBlobs) {
  Rng rng(7);
  const Eigen::MatrixXd centres = four_centres_3d();
  const double sigma = 0.05;
  const Eigen::MatrixXd train = blobs(centres, 200, sigma, rng);
  const Eigen::MatrixXd test = blobs(centres, 100, sigma, rng);
  Gwr net(3, 0);
  net.initialize(train, rng);
  EXPECT_EQ(net.size(), 2);
  net.train(train, 20, rng);

  EXPECT_GT(net.size(), 8);
  EXPECT_LT(net.size(), 200);
  // A sample lies sigma sqrt(3) ~ 0.087 from its centre on average; the insertion
  // distance is -ln 0.9 ~ 0.105, so the nodes must do clearly better than the centres.
  const double error = net.quantisation_error(test);
  EXPECT_LT(error, 0.06) << net.size() << " nodes";
  for (Eigen::Index c = 0; c < centres.cols(); ++c) {
    const GwrMatch m = net.best_matching(centres.col(c));
    EXPECT_LT(m.distance, 2 * sigma) << "blob " << c << " has no node near its centre";
  }
  // Edges age only when one of their ends wins, so a pair of nodes inserted early
  // between blobs and then outcompeted can survive, joined to each other (Marsland et
  // al.'s rule has no other removal). Over 200 seeds at most 4 of 46 or more nodes were
  // such; allow a tenth.
  int off_the_data = 0;
  for (int i = 0; i < net.size(); ++i) {
    EXPECT_GT(net.habituation(i), 0);
    EXPECT_LE(net.habituation(i), 1);
    EXPECT_FALSE(net.neighbours(i).empty()) << "node " << i << " is isolated";
    double nearest = 1e9;
    for (Eigen::Index k = 0; k < train.cols(); ++k)
      nearest = std::min(nearest, (train.col(k) - net.weight(i)).norm());
    off_the_data += nearest > 0.2;
  }
  EXPECT_LE(off_the_data, net.size() / 10);
}

TEST(GwrGrowth, CoversARing) {
  Rng rng(11);
  Eigen::MatrixXd ring(2, 2000);
  for (Eigen::Index k = 0; k < ring.cols(); ++k) {
    const double angle = 2 * std::numbers::pi * rng.uniform();
    ring.col(k) << std::cos(angle), std::sin(angle);
  }
  Gwr net(2, 0);
  net.train(ring, 10, rng);
  EXPECT_LT(net.quantisation_error(ring), 0.06) << net.size() << " nodes";
  // Every twelfth of the ring has a node on it.
  for (int sector = 0; sector < 12; ++sector) {
    const double angle = 2 * std::numbers::pi * (sector + 0.5) / 12;
    EXPECT_LT(net.best_matching(Eigen::Vector2d(std::cos(angle), std::sin(angle))).distance, 0.15)
        << "sector " << sector;
  }
}

TEST(GwrGrowth, DoesNotGrowOnOnePointRepeated) {
  const Eigen::MatrixXd same = Eigen::Vector3d(0.3, -2, 5).replicate(1, 100);
  Rng rng(3);
  Gwr net(3, 0);
  net.train(same, 10, rng);
  EXPECT_EQ(net.size(), 2);
  EXPECT_NEAR(net.quantisation_error(same), 0, 1e-12);
}

TEST(GwrHabituation, FollowsTheEquationStepByStep) {
  const GwrParams p;
  Gwr net(2, 0, p);
  const Eigen::Vector2d a(0, 0);
  net.add_node(a);
  net.add_node(Eigen::Vector2d(1, 0));
  // Closed form of h <- h + tau (kappa (1 - h) - 1) from h = 1, written out here.
  const double fixed_point = 1 - 1 / p.kappa;
  double previous_b = 1;
  for (int t = 1; t <= 40; ++t) {
    const GwrStep step = net.step(a);  // the input sits on node 0: activity 1, no insertion
    EXPECT_FALSE(step.inserted);
    EXPECT_DOUBLE_EQ(step.activity, 1);
    const double best = fixed_point + (1 - fixed_point) * std::pow(1 - p.tau_b * p.kappa, t);
    const double neighbour = fixed_point + (1 - fixed_point) * std::pow(1 - p.tau_n * p.kappa, t);
    ASSERT_NEAR(net.habituation(0), best, 1e-12) << "step " << t;
    ASSERT_NEAR(net.habituation(1), neighbour, 1e-12) << "step " << t;
    EXPECT_LT(net.habituation(0), previous_b);
    EXPECT_GT(net.habituation(0), fixed_point);
    previous_b = net.habituation(0);
  }
  // 8 wins take the best node below h_T = 0.1 (gwr.h).
  EXPECT_GT(fixed_point + (1 - fixed_point) * std::pow(1 - p.tau_b * p.kappa, 7), 0.1);
  EXPECT_LT(fixed_point + (1 - fixed_point) * std::pow(1 - p.tau_b * p.kappa, 8), 0.1);
}

TEST(GwrHabituation, InsertsOnlyOnceTheBestNodeIsHabituated) {
  Gwr net(1, 0);
  net.add_node(Eigen::VectorXd::Constant(1, 0.0));
  net.add_node(Eigen::VectorXd::Constant(1, 5.0));
  const Eigen::VectorXd far = Eigen::VectorXd::Constant(1, 1.0);  // activity e^-1 < 0.9
  int steps = 0;
  while (!net.step(far).inserted) ++steps;
  // The best node wins with h = 1, 0.685, ... and spawns once h < 0.1 (8 wins), though
  // it moves towards the input on the way.
  EXPECT_EQ(steps, 8);
  EXPECT_EQ(net.size(), 3);
}

TEST(GwrEdges, OldEdgesGoAndIsolatedNodesWithThem) {
  GwrParams p;
  p.max_age = 5;
  Gwr net(2, 0, p);
  const Eigen::Vector2d a(0, 0), b(1, 0), c(0, 0.3), d(-1, 0);
  for (const auto& v : {a, b, c, d}) net.add_node(v);
  net.set_edge(0, 1, 5);  // will age to 6 > max_age: removed, b isolated
  net.set_edge(0, 3, 4);  // will age to 5: kept
  net.step(a);            // best node a, second c
  ASSERT_EQ(net.size(), 3);
  EXPECT_GT(net.best_matching(b).distance, 0.5);  // b went
  const int ia = node_at(net, a);
  const int ic = net.best_matching(c).node;
  const int id = net.best_matching(d).node;
  EXPECT_EQ(net.edge_age(ia, ic), 1);
  EXPECT_EQ(net.edge_age(ia, id), 5);
  EXPECT_EQ(net.edges().size(), 2u);
}

TEST(GwrGrowth, RespectsMaxNodes) {
  Rng rng(5);
  const Eigen::MatrixXd train = blobs(four_centres_3d(), 200, 0.05, rng);
  GwrParams p;
  p.max_nodes = 10;
  Gwr net(3, 0, p);
  net.initialize(train, rng);
  for (int epoch = 0; epoch < 10; ++epoch)
    for (Eigen::Index k = 0; k < train.cols(); ++k) {
      net.step(train.col(k));
      ASSERT_LE(net.size(), 10);
    }
  EXPECT_EQ(net.size(), 10);
  EXPECT_THROW(net.add_node(Eigen::Vector3d::Zero()), std::invalid_argument);
}

TEST(GwrLabels, LabelWellSeparatedBlobs) {
  Rng rng(21);
  Eigen::MatrixXd centres(2, 3);
  centres << 0, 2, 0,  //
      0, 0, 2;
  std::vector<int> labels, test_labels;
  const Eigen::MatrixXd train = blobs(centres, 150, 0.1, rng, &labels);
  const Eigen::MatrixXd test = blobs(centres, 100, 0.1, rng, &test_labels);
  // Supervised training, and unsupervised training labelled afterwards.
  Gwr supervised(2, 7);
  supervised.train(train, labels, 10, rng);
  Gwr unsupervised(2, 7);
  unsupervised.train(train, 10, rng);
  for (int i = 0; i < unsupervised.size(); ++i) EXPECT_FALSE(unsupervised.node_label(i));
  EXPECT_FALSE(unsupervised.predict(test.col(0)));
  unsupervised.label(train, labels);
  for (const Gwr* net : {&supervised, &unsupervised})
    for (Eigen::Index k = 0; k < test.cols(); ++k)
      ASSERT_EQ(net->predict(test.col(k)), test_labels[static_cast<std::size_t>(k)])
          << "sample " << k << (net == &supervised ? " supervised" : " labelled afterwards");
  unsupervised.clear_labels();
  EXPECT_FALSE(unsupervised.predict(test.col(0)));
}

TEST(GwrLabels, TiesGoToTheSmallestLabelAndEmptyNodesToTheNearestLabelled) {
  Gwr net(1, 4);
  for (double v : {0.0, 1.0, 2.0, 10.0}) net.add_node(Eigen::VectorXd::Constant(1, v));
  const std::vector<double> tie = {0, 3, 3, 1};
  const std::vector<double> three = {0, 0, 0, 0.5};
  net.set_histogram(0, tie);
  net.set_histogram(3, three);
  EXPECT_EQ(net.node_label(0), 1);
  EXPECT_FALSE(net.node_label(1));
  const auto at = [](double v) { return Eigen::VectorXd::Constant(1, v); };
  EXPECT_EQ(net.predict(at(0.1)), 1);
  EXPECT_EQ(net.predict(at(1.2)), 1);  // node 1 is empty: node 0 is the nearest labelled
  EXPECT_EQ(net.predict(at(7.0)), 3);  // node 2 is empty: node 3 is nearer than node 0
}

TEST(GwrLabels, DecayForgetsOtherLabels) {
  GwrParams p;
  p.label_decay = 0.5;
  Gwr net(1, 3, p);
  net.add_node(Eigen::VectorXd::Zero(1));
  net.add_node(Eigen::VectorXd::Constant(1, 1.0));
  const Eigen::MatrixXd x = Eigen::MatrixXd::Zero(1, 3);
  const std::vector<int> labels = {2, 2, 0};
  net.label(x, labels);
  EXPECT_DOUBLE_EQ(net.histogram(0)[0], 1);
  EXPECT_DOUBLE_EQ(net.histogram(0)[2], 1);  // 1 + 1, then halved
  EXPECT_EQ(net.node_label(0), 0);
}

Gwr trained_labelled(std::uint64_t seed) {
  Rng rng(seed);
  std::vector<int> labels;
  const Eigen::MatrixXd train = blobs(four_centres_3d(), 100, 0.08, rng, &labels);
  Gwr net(3, 7);
  net.train(train, labels, 5, rng);
  return net;
}

TEST(GwrFile, RoundTripGivesTheSameMatchesAndLabels) {
  const Gwr net = trained_labelled(1);
  const auto file = test::temp_dir("gwr") / "layer2.gwr";
  save_gwr(file, net);
  const Gwr back = load_gwr(file);
  ASSERT_EQ(back.size(), net.size());
  EXPECT_EQ(back.weights(), net.weights());
  EXPECT_EQ(back.edges(), net.edges());
  for (int i = 0; i < net.size(); ++i) {
    EXPECT_EQ(back.habituation(i), net.habituation(i));
    EXPECT_TRUE(std::ranges::equal(back.histogram(i), net.histogram(i)));
  }
  Rng rng(99);
  for (int k = 0; k < 500; ++k) {
    const Eigen::Vector3d x(1.4 * rng.uniform() - 0.2, 1.4 * rng.uniform() - 0.2,
                            1.4 * rng.uniform() - 0.2);
    ASSERT_EQ(back.best_matching(x).node, net.best_matching(x).node);
    ASSERT_EQ(back.best_matching(x).distance, net.best_matching(x).distance);
    ASSERT_EQ(back.predict(x), net.predict(x));
  }
  EXPECT_EQ(gwr_to_text(back), test::read_file(file));
}

TEST(GwrFile, RefusesAChangedDigit) {
  const auto file = test::temp_dir("gwr_bad") / "net.gwr";
  save_gwr(file, trained_labelled(2));
  std::string text = test::read_file(file);
  const auto node = text.find("\nnode ");
  const auto digit = text.find_first_of("123456789", node + 6);
  text[digit] = text[digit] == '9' ? '8' : static_cast<char>(text[digit] + 1);
  test::write_file(file, text);
  try {
    load_gwr(file);
    FAIL() << "a changed digit was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr(file.string()));
    EXPECT_THAT(e.what(), HasSubstr("checksum mismatch"));
  }
}

// Malformed content under a correct checksum: the message names the line.
std::string resealed(std::string text, const std::string& from, const std::string& to) {
  text = text.substr(0, text.rfind("checksum "));
  text.replace(text.find(from), from.size(), to);
  return text + fmt::format("checksum {:016x}\n", fnv1a(text));
}

TEST(GwrFile, RefusesMalformedContentNamingTheLine) {
  const std::string good = gwr_to_text(trained_labelled(3));
  const auto error = [](const std::string& text) {
    try {
      gwr_from_text(text, "net.gwr");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_THAT(error(resealed(good, "\ntau_b 0.3\n", "\ntau_b 2\n")),
              HasSubstr("net.gwr:8: GWR parameter tau_b must be in"));
  EXPECT_THAT(error(resealed(good, "\nnode 0.", "\nnode 1.5 0.")), HasSubstr("net.gwr:16: "));
  EXPECT_THAT(error(resealed(good, "\nedges ", "\nedgez ")), HasSubstr("expected 'edges'"));
  EXPECT_THAT(error(resealed(good, "\nedge 0 ", "\nedge 0 0 ")), HasSubstr("needs 3 integers"));
  EXPECT_THAT(error(good.substr(0, good.size() / 2)), HasSubstr("checksum"));
  EXPECT_THAT(error("hello\n"), HasSubstr("net.gwr:1: not a saved GWR network"));
  EXPECT_THROW(load_gwr(test::temp_dir("gwr_none") / "missing.gwr"), std::invalid_argument);
}

TEST(GwrGrowth, DeterministicForASeed) {
  EXPECT_EQ(gwr_to_text(trained_labelled(4)), gwr_to_text(trained_labelled(4)));
  EXPECT_NE(gwr_to_text(trained_labelled(4)), gwr_to_text(trained_labelled(5)));
}

TEST(GwrParamsCheck, RefusesValuesOutsideTheirRanges) {
  GwrParams p;
  p.kappa = 1;
  EXPECT_THROW(Gwr(2, 0, p), std::invalid_argument);
  p = {};
  p.tau_b = 1;  // tau kappa > 1 would overshoot the fixed point
  EXPECT_THROW(Gwr(2, 0, p), std::invalid_argument);
  p = {};
  p.max_nodes = 1;
  EXPECT_THROW(Gwr(2, 0, p), std::invalid_argument);
  EXPECT_THROW(Gwr(0, 0), std::invalid_argument);
  Gwr net(2, 3);
  net.add_node(Eigen::Vector2d::Zero());
  EXPECT_THROW(net.step(Eigen::Vector2d::Zero()), std::logic_error);
  net.add_node(Eigen::Vector2d::Ones());
  EXPECT_THROW(net.step(Eigen::Vector3d::Zero()), std::invalid_argument);
  EXPECT_THROW(net.step(Eigen::Vector2d::Zero(), 3), std::invalid_argument);
}

}  // namespace
}  // namespace irl::gesture
