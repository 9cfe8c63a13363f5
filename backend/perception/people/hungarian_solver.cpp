#include "backend/perception/people/hungarian_solver.h"

#include <limits>

namespace attendant::perception {

void HungarianSolver::solveWide(int rows, int cols) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // 1-based rows and columns; column 0 is the virtual start of each path.
  row_potential_.assign(rows + 1, 0.0);
  col_potential_.assign(cols + 1, 0.0);
  col_row_.assign(cols + 1, 0);
  way_.assign(cols + 1, 0);
  for (int row = 1; row <= rows; ++row) {
    col_row_[0] = row;
    int col0 = 0;
    min_slack_.assign(cols + 1, kInf);
    used_.assign(cols + 1, 0);
    do {
      used_[col0] = 1;
      const int row0 = col_row_[col0];
      double delta = kInf;
      int col1 = 0;
      for (int col = 1; col <= cols; ++col) {
        if (used_[col]) continue;
        const double reduced =
            cost_(row0 - 1, col - 1) - row_potential_[row0] - col_potential_[col];
        if (reduced < min_slack_[col]) {
          min_slack_[col] = reduced;
          way_[col] = col0;
        }
        if (min_slack_[col] < delta) {
          delta = min_slack_[col];
          col1 = col;
        }
      }
      for (int col = 0; col <= cols; ++col) {
        if (used_[col]) {
          row_potential_[col_row_[col]] += delta;
          col_potential_[col] -= delta;
        } else {
          min_slack_[col] -= delta;
        }
      }
      col0 = col1;
    } while (col_row_[col0] != 0);
    // Flip the alternating path back to the start.
    do {
      const int col1 = way_[col0];
      col_row_[col0] = col_row_[col1];
      col0 = col1;
    } while (col0 != 0);
  }
}

double HungarianSolver::solve(const Eigen::MatrixXd& cost, std::vector<int>* row_to_col) {
  const int rows = static_cast<int>(cost.rows());
  const int cols = static_cast<int>(cost.cols());
  row_to_col->assign(rows, -1);
  if (rows == 0 || cols == 0) return 0.0;
  const bool transposed = rows > cols;
  if (transposed) {
    cost_ = cost.transpose();
  } else {
    cost_ = cost;
  }
  const int n = transposed ? cols : rows;
  const int m = transposed ? rows : cols;
  solveWide(n, m);
  double total = 0.0;
  for (int col = 1; col <= m; ++col) {
    const int row = col_row_[col];
    if (row == 0) continue;
    total += cost_(row - 1, col - 1);
    if (transposed) {
      (*row_to_col)[col - 1] = row - 1;
    } else {
      (*row_to_col)[row - 1] = col - 1;
    }
  }
  return total;
}

double HungarianSolver::solveWithMisses(const Eigen::MatrixXd& cost,
                                        const Eigen::VectorXd& miss_cost,
                                        std::vector<int>* row_to_col) {
  const int rows = static_cast<int>(cost.rows());
  const int cols = static_cast<int>(cost.cols());
  row_to_col->assign(rows, -1);
  if (rows == 0) return 0.0;
  // One "miss" column per row, to the right of the real ones: row i's own
  // costs miss_cost(i); the others cost more than any miss, so an optimum
  // never uses them (giving each of those rows its own miss instead is
  // cheaper). With rows <= cols + rows the problem is always wide.
  const double never = miss_cost.maxCoeff() + 1.0;
  cost_.resize(rows, cols + rows);
  cost_.leftCols(cols) = cost;
  cost_.rightCols(rows).setConstant(never);
  cost_.rightCols(rows).diagonal() = miss_cost;
  solveWide(rows, cols + rows);
  double total = 0.0;
  for (int col = 1; col <= cols + rows; ++col) {
    const int row = col_row_[col];
    if (row == 0) continue;
    total += cost_(row - 1, col - 1);
    if (col <= cols) (*row_to_col)[row - 1] = col - 1;
  }
  return total;
}

}  // namespace attendant::perception
