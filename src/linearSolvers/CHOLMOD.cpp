// Sparse Cholesky from SuiteSparse CHOLMOD (through Eigen's CholmodSupport):
// exact to round-off, the reference the iterative solvers are checked against.

#include "LinearSolver.hpp"

#include <Eigen/CholmodSupport>

namespace mps {

class CHOLMOD : public LinearSolver {
public:
    explicit CHOLMOD(const Dictionary& dict) : LinearSolver(dict, "CHOLMOD") {}

protected:
    int iterate(const SparseMatrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x, double) override
    {
        colMajor_ = A;  // CHOLMOD takes column-major storage
        llt_.compute(colMajor_);
        if (llt_.info() != Eigen::Success) {
            x.setConstant(std::numeric_limits<double>::quiet_NaN());
            return 0;
        }
        x = llt_.solve(b);
        return 1;
    }

private:
    Eigen::SparseMatrix<double> colMajor_;
    Eigen::CholmodDecomposition<Eigen::SparseMatrix<double>, Eigen::Lower> llt_;
};

MPS_ADD_TO_RUN_TIME_SELECTION_TABLE(LinearSolver, CHOLMOD, CHOLMOD)

} // namespace mps
