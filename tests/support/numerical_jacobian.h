#pragma once
// Central-difference Jacobian for checking analytic Jacobians (Basalt style):
//   J(:, j) = (f(x + h e_j) - f(x - h e_j)) / (2 h),
// truncation error O(h^2 f''') and rounding error O(eps |f| / h); h = 1e-6 balances the two for
// functions of order 1 with order-1 derivatives (~1e-10 absolute).
#include <Eigen/Core>

namespace winta::test {

// f: Eigen::VectorXd (size x.size()) -> Eigen::VectorXd (any fixed size m for all inputs).
template <typename F>
Eigen::MatrixXd numerical_jacobian(F&& f, const Eigen::VectorXd& x, double h = 1e-6) {
  const Eigen::VectorXd f0 = f(x);
  Eigen::MatrixXd J(f0.size(), x.size());
  for (Eigen::Index j = 0; j < x.size(); ++j) {
    Eigen::VectorXd xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    J.col(j) = (f(xp) - f(xm)) / (2.0 * h);
  }
  return J;
}

}  // namespace winta::test
