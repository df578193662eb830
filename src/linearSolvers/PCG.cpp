// Preconditioned conjugate gradient (Eigen), preconditioner `diagonal`
// (Jacobi) or `incompleteCholesky`. Lower|Upper on a row-major matrix lets
// Eigen run the products on all OpenMP threads.

#include "LinearSolver.hpp"

#include <Eigen/IterativeLinearSolvers>

namespace mps {

class PCG : public LinearSolver {
public:
    explicit PCG(const Dictionary& dict)
        : LinearSolver(dict, "PCG"),
          preconditioner_(dict.getWordOf("preconditioner", {"diagonal", "incompleteCholesky", "none"}, "diagonal"))
    {
    }

protected:
    int iterate(const SparseMatrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x, double target) override
    {
        if (preconditioner_ == "incompleteCholesky") return iterateWith(ic_, A, b, x, target);
        if (preconditioner_ == "none") return iterateWith(plain_, A, b, x, target);
        return iterateWith(diag_, A, b, x, target);
    }

private:
    std::string preconditioner_;
    Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper, Eigen::DiagonalPreconditioner<double>> diag_;
    Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper, Eigen::IdentityPreconditioner> plain_;
    Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper, Eigen::IncompleteCholesky<double>> ic_;
};

MPS_ADD_TO_RUN_TIME_SELECTION_TABLE(LinearSolver, PCG, PCG)

} // namespace mps
