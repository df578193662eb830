// BiCGSTAB (Eigen) with `diagonal` or `incompleteLUT` preconditioning; for
// users who add non-symmetric terms, and as a cross-check of PCG.

#include "LinearSolver.hpp"

#include <Eigen/IterativeLinearSolvers>

namespace mps {

class PBiCGStab : public LinearSolver {
public:
    explicit PBiCGStab(const Dictionary& dict)
        : LinearSolver(dict, "PBiCGStab"),
          preconditioner_(dict.getWordOf("preconditioner", {"diagonal", "incompleteLUT"}, "diagonal"))
    {
    }

protected:
    int iterate(const SparseMatrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x, double target) override
    {
        if (preconditioner_ == "incompleteLUT") return iterateWith(ilu_, A, b, x, target);
        return iterateWith(diag_, A, b, x, target);
    }

private:
    std::string preconditioner_;
    Eigen::BiCGSTAB<SparseMatrix, Eigen::DiagonalPreconditioner<double>> diag_;
    Eigen::BiCGSTAB<SparseMatrix, Eigen::IncompleteLUT<double>> ilu_;
};

MPS_ADD_TO_RUN_TIME_SELECTION_TABLE(LinearSolver, PBiCGStab, PBiCGStab)

} // namespace mps
