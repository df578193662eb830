#pragma once
// Linear solvers for the pressure Poisson equation, configured OpenFOAM
// style in system/mpsSolution:
//     solvers { p { solver PCG; preconditioner diagonal; tolerance 1e-8; relTol 0; maxIter 1000; } }
// The matrix is the negated PPE: symmetric positive definite.

#include "runTimeSelection/RunTimeSelection.hpp"

#include <Eigen/Sparse>

namespace mps {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

struct SolverPerformance {
    std::string solver;
    double initialResidual = 0;   // |b - A x0| / |b|
    double finalResidual = 0;     // |b - A x| / |b|
    int iterations = 0;
    bool converged = false;
};

class LinearSolver {
public:
    using Table = RunTimeSelectionTable<LinearSolver, const Dictionary&>;
    virtual ~LinearSolver() = default;

    // `dict` is the field's dictionary (solvers.p), as in OpenFOAM.
    static std::unique_ptr<LinearSolver> New(const Dictionary& dict);

    // Solves A x = b starting from x (warm start).
    SolverPerformance solve(const SparseMatrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x);

    const std::string& name() const { return name_; }
    // One line for the run's header, e.g. the preconditioner and its settings.
    virtual std::string describe() const { return name_; }
    // Statistics for the end of the run ("" when there are none).
    virtual std::string summary() const { return ""; }
    // Whether each row should hold its diagonal first (hypre's layout: the
    // matrix is then used in place, without a copy). Any order is accepted.
    virtual bool wantsDiagonalFirst() const { return false; }
    // The unknowns were renumbered (a re-sort into cell order): state kept
    // from earlier matrices, such as a multigrid hierarchy, no longer fits.
    virtual void unknownsRenumbered() {}

protected:
    explicit LinearSolver(const Dictionary& dict, std::string name);
    // Iterates to relative residual `target`; returns iterations (0 for direct).
    virtual int iterate(const SparseMatrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x, double target) = 0;

    // One Eigen iterative solve from the guess in x; returns the iterations.
    template<class EigenSolver>
    int iterateWith(EigenSolver& s, const SparseMatrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x, double target)
    {
        s.setTolerance(target);
        s.setMaxIterations(maxIter_);
        s.compute(A);
        x = s.solveWithGuess(b, x);
        return static_cast<int>(s.iterations());
    }

    double tolerance_, relTol_;
    int maxIter_;

private:
    double residual(const SparseMatrix& A, const Eigen::VectorXd& b, const Eigen::VectorXd& x);

    std::string name_;
    Eigen::VectorXd r_;  // reused: no allocation per solve
};

} // namespace mps
