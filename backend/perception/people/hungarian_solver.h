// Minimum-cost assignment (the Hungarian / Kuhn-Munkres method), O(n^2 m)
// for an n x m cost matrix with n <= m (O(n^3) when square).
//
// Shortest augmenting paths with row and column potentials: each row is
// added in turn and the cheapest alternating path to a free column, in
// reduced costs, is found Dijkstra-style; the potentials keep reduced costs
// non-negative so every augmentation stays optimal.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace attendant::perception {

// Not thread-safe (reuses buffers); one instance per caller.
class HungarianSolver {
 public:
  // Assigns every row to a distinct column (or, with more rows than columns,
  // every column to a distinct row) minimising the summed cost. On return
  // (*row_to_col)[i] is row i's column, or -1 if row i is unassigned (only when
  // rows > cols). Returns the total cost. Precondition: all costs finite.
  double solve(const Eigen::MatrixXd& cost, std::vector<int>* row_to_col);
  // Gated assignment: like solve(), but row i may also stay unassigned at
  // miss_cost(i) (one entry per row), and any number of rows may. Minimises
  // the summed cost of the pairs made plus the misses of the rows left out,
  // so no row is handed a poor column just so that another row can take a
  // good one, which a full matching (solve() with a large cost on gated-out
  // pairs) does: it first maximises the number of pairs. (*row_to_col)[i] is
  // -1 for a row left out. Returns the total. Precondition: all costs finite.
  double solveWithMisses(const Eigen::MatrixXd& cost, const Eigen::VectorXd& miss_cost,
                         std::vector<int>* row_to_col);

 private:
  // The n <= m case on cost_ (rows x cols); fills col_row_.
  void solveWide(int rows, int cols);

  Eigen::MatrixXd cost_;
  std::vector<double> row_potential_;
  std::vector<double> col_potential_;
  std::vector<double> min_slack_;
  std::vector<int> col_row_;  // 1-based row owning each column (0 = free); index 0 is a sentinel
  std::vector<int> way_;
  std::vector<char> used_;
};

}  // namespace attendant::perception
