// Preconditioned conjugate gradient. Preconditioners: `diagonal` (Jacobi),
// `incompleteCholesky` and `none` run Eigen's CG, whose products use all
// OpenMP threads (Lower|Upper on a row-major matrix); `BoomerAMG` runs
// hypre's CG with an algebraic-multigrid V-cycle (HypreBoomerAMG.hpp).
// The preconditioner is a word or, as in OpenFOAM, a dictionary:
//     preconditioner BoomerAMG;
//     preconditioner { preconditioner BoomerAMG; strongThreshold 0.25; reuse 25; }

#include "HypreBoomerAMG.hpp"
#include "LinearSolver.hpp"

#include <Eigen/IterativeLinearSolvers>

#include <sstream>

namespace mps {

namespace {
const std::vector<std::string> preconditioners{"diagonal", "incompleteCholesky", "none", "BoomerAMG"};
}

class PCG : public LinearSolver {
public:
    explicit PCG(const Dictionary& dict)
        : LinearSolver(dict, "PCG"),
          preconditioner_(dict.isDict("preconditioner")
                              ? dict.subDict("preconditioner").getWordOf("preconditioner", preconditioners)
                              : dict.getWordOf("preconditioner", preconditioners, "diagonal"))
    {
        if (preconditioner_ == "BoomerAMG") {
            amgSettings_ = dict.isDict("preconditioner") ? BoomerAMGSettings::read(dict.subDict("preconditioner"))
                                                         : BoomerAMGSettings();
            amg_ = std::make_unique<HypreBoomerAMGCG>(amgSettings_);
        }
    }

    std::string describe() const override
    {
        return "PCG, preconditioner " + (amg_ ? amgSettings_.describe() : preconditioner_);
    }

    bool wantsDiagonalFirst() const override { return amg_ != nullptr; }
    void unknownsRenumbered() override
    {
        if (amg_) amg_->discardHierarchy();
    }

    std::string summary() const override
    {
        if (!amg_) return "";
        const auto& s = amg_->statistics();
        std::ostringstream os;
        os << "BoomerAMG: " << s.setups << " hierarchy setups, " << s.setupSeconds << " s setup, " << s.solveSeconds
           << " s CG solve";
        return os.str();
    }

protected:
    int iterate(const SparseMatrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x, double target) override
    {
        if (amg_) return amg_->solve(A, b, x, target, maxIter_);
        if (preconditioner_ == "incompleteCholesky") return iterateWith(ic_, A, b, x, target);
        if (preconditioner_ == "none") return iterateWith(plain_, A, b, x, target);
        return iterateWith(diag_, A, b, x, target);
    }

private:
    std::string preconditioner_;
    BoomerAMGSettings amgSettings_;
    std::unique_ptr<HypreBoomerAMGCG> amg_;
    Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper, Eigen::DiagonalPreconditioner<double>> diag_;
    Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper, Eigen::IdentityPreconditioner> plain_;
    Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper, Eigen::IncompleteCholesky<double>> ic_;
};

MPS_ADD_TO_RUN_TIME_SELECTION_TABLE(LinearSolver, PCG, PCG)

} // namespace mps
