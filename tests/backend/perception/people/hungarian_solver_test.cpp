#include "backend/perception/people/hungarian_solver.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <set>

#include "backend/core/rng.h"

namespace attendant::perception {
namespace {

// Minimum over every injective row -> column map (rows <= cols), by
// enumerating column permutations.
double bruteForce(const Eigen::MatrixXd& cost) {
  const int rows = static_cast<int>(cost.rows());
  const int cols = static_cast<int>(cost.cols());
  std::vector<int> perm(cols);
  std::iota(perm.begin(), perm.end(), 0);
  double best = std::numeric_limits<double>::infinity();
  do {
    double total = 0.0;
    for (int i = 0; i < rows; ++i) total += cost(i, perm[i]);
    best = std::min(best, total);
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

double costOf(const Eigen::MatrixXd& cost, const std::vector<int>& row_to_col) {
  double total = 0.0;
  for (std::size_t i = 0; i < row_to_col.size(); ++i) {
    if (row_to_col[i] >= 0) total += cost(static_cast<int>(i), row_to_col[i]);
  }
  return total;
}

void expectValidAssignment(const Eigen::MatrixXd& cost, const std::vector<int>& row_to_col) {
  ASSERT_EQ(row_to_col.size(), static_cast<std::size_t>(cost.rows()));
  std::set<int> used;
  int assigned = 0;
  for (int c : row_to_col) {
    if (c < 0) continue;
    ASSERT_LT(c, cost.cols());
    EXPECT_TRUE(used.insert(c).second) << "column " << c << " used twice";
    ++assigned;
  }
  EXPECT_EQ(assigned, std::min(cost.rows(), cost.cols()));
}

TEST(HungarianSolver, KnownThreeByThree) {
  Eigen::MatrixXd cost(3, 3);
  cost << 4, 1, 3,  //
      2, 0, 5,      //
      3, 2, 2;
  HungarianSolver solver;
  std::vector<int> assignment;
  EXPECT_DOUBLE_EQ(solver.solve(cost, &assignment), 5.0);  // 1 + 2 + 2
  EXPECT_EQ(assignment, (std::vector<int>{1, 0, 2}));
}

TEST(HungarianSolver, MatchesBruteForceOnRandomMatrices) {
  Rng rng(20240611);
  HungarianSolver solver;
  std::vector<int> assignment;
  for (int trial = 0; trial < 400; ++trial) {
    const int rows = static_cast<int>(rng.uniformInt(1, 6));
    const int cols = static_cast<int>(rng.uniformInt(1, 6));
    Eigen::MatrixXd cost(rows, cols);
    const bool integers = trial % 2 == 0;  // integer costs make ties common
    for (int i = 0; i < rows; ++i) {
      for (int j = 0; j < cols; ++j) {
        cost(i, j) = integers ? static_cast<double>(rng.uniformInt(-5, 5)) : rng.uniform(-10, 10);
      }
    }
    const double total = solver.solve(cost, &assignment);
    expectValidAssignment(cost, assignment);
    EXPECT_NEAR(total, costOf(cost, assignment), 1e-9);
    const double expected = rows <= cols ? bruteForce(cost) : bruteForce(cost.transpose());
    EXPECT_NEAR(total, expected, 1e-9) << "trial " << trial << "\n" << cost;
  }
}

TEST(HungarianSolver, EmptyAndDegenerateInputs) {
  HungarianSolver solver;
  std::vector<int> assignment;
  EXPECT_EQ(solver.solve(Eigen::MatrixXd(0, 3), &assignment), 0.0);
  EXPECT_TRUE(assignment.empty());
  EXPECT_EQ(solver.solve(Eigen::MatrixXd(2, 0), &assignment), 0.0);
  EXPECT_EQ(assignment, (std::vector<int>{-1, -1}));
  // More rows than columns: the cheapest rows win the columns.
  Eigen::MatrixXd tall(3, 1);
  tall << 5, 1, 3;
  EXPECT_DOUBLE_EQ(solver.solve(tall, &assignment), 1.0);
  EXPECT_EQ(assignment, (std::vector<int>{-1, 0, -1}));
}

// Minimum over every partial injective row -> column map, a row left out
// costing its miss: each row in turn takes a free column or its miss.
double bruteForceWithMisses(const Eigen::MatrixXd& cost, const Eigen::VectorXd& miss, int row,
                            std::vector<char>* used) {
  if (row == cost.rows()) return 0.0;
  double best = miss(row) + bruteForceWithMisses(cost, miss, row + 1, used);
  for (int col = 0; col < cost.cols(); ++col) {
    if ((*used)[col]) continue;
    (*used)[col] = 1;
    best = std::min(best, cost(row, col) + bruteForceWithMisses(cost, miss, row + 1, used));
    (*used)[col] = 0;
  }
  return best;
}

// The tracker's case (follow_corner seed 45): track 0 is on the user (cost
// -6.0) with wall clutter in its gate (-0.8); track 1, a new track on a door
// jamb, has the user in its gate (3.5) and the clutter out of it. A full
// matching pushes track 0 onto the clutter so that track 1 can take the
// user; with misses at each track's gate edge track 0 keeps the user.
TEST(HungarianSolver, MissesKeepTheNearPairInsteadOfTwoFarOnes) {
  Eigen::MatrixXd cost(2, 2);
  cost << -6.0, -0.8,  //
      3.5, 1e6;
  Eigen::VectorXd miss(2);
  miss << 3.2, 3.9;
  HungarianSolver solver;
  std::vector<int> assignment;
  solver.solve(cost, &assignment);
  EXPECT_EQ(assignment, (std::vector<int>{1, 0})) << "the full matching this guards against";
  EXPECT_DOUBLE_EQ(solver.solveWithMisses(cost, miss, &assignment), -6.0 + 3.9);
  EXPECT_EQ(assignment, (std::vector<int>{0, -1}));
  // A pair cheaper than the miss is still made.
  miss << 3.2, 4.0;
  cost(1, 1) = 3.0;
  solver.solveWithMisses(cost, miss, &assignment);
  EXPECT_EQ(assignment, (std::vector<int>{0, 1}));
}

TEST(HungarianSolver, WithMissesMatchesBruteForceOnRandomMatrices) {
  Rng rng(77);
  HungarianSolver solver;
  std::vector<int> assignment;
  for (int trial = 0; trial < 400; ++trial) {
    const int rows = static_cast<int>(rng.uniformInt(1, 5));
    const int cols = static_cast<int>(rng.uniformInt(0, 5));
    Eigen::MatrixXd cost(rows, cols);
    Eigen::VectorXd miss(rows);
    const bool integers = trial % 2 == 0;  // ties between pairs and misses
    for (int i = 0; i < rows; ++i) {
      for (int j = 0; j < cols; ++j) {
        cost(i, j) = integers ? static_cast<double>(rng.uniformInt(-5, 5)) : rng.uniform(-10, 10);
      }
      miss(i) = integers ? static_cast<double>(rng.uniformInt(-5, 5)) : rng.uniform(-10, 10);
    }
    const double total = solver.solveWithMisses(cost, miss, &assignment);
    ASSERT_EQ(assignment.size(), static_cast<std::size_t>(rows));
    std::set<int> used_cols;
    double recomputed = 0.0;
    for (int i = 0; i < rows; ++i) {
      const int c = assignment[i];
      if (c < 0) {
        recomputed += miss(i);
        continue;
      }
      ASSERT_LT(c, cols);
      EXPECT_TRUE(used_cols.insert(c).second) << "column " << c << " used twice";
      recomputed += cost(i, c);
    }
    EXPECT_NEAR(total, recomputed, 1e-9);
    std::vector<char> used(cols, 0);
    EXPECT_NEAR(total, bruteForceWithMisses(cost, miss, 0, &used), 1e-9)
        << "trial " << trial << "\n"
        << cost << "\nmiss " << miss.transpose();
  }
}

TEST(HungarianSolver, LargerSquareMatchesAGreedyLowerBoundCheck) {
  // 60 x 60: the optimum is at most any permutation's cost and at least the
  // sum of row minima.
  Rng rng(3);
  const int n = 60;
  Eigen::MatrixXd cost(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) cost(i, j) = rng.uniform(0, 100);
  }
  HungarianSolver solver;
  std::vector<int> assignment;
  const double total = solver.solve(cost, &assignment);
  expectValidAssignment(cost, assignment);
  EXPECT_LE(total, cost.trace());
  EXPECT_GE(total, cost.rowwise().minCoeff().sum() - 1e-9);
}

}  // namespace
}  // namespace attendant::perception
