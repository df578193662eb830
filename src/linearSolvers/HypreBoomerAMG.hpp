#pragma once
// Conjugate gradients preconditioned by one V-cycle of hypre's BoomerAMG
// (algebraic multigrid, Henson & Yang 2002), on one process. Selected as
//     solvers { p { solver PCG; preconditioner BoomerAMG; ... } }
// with the multigrid's knobs in an optional sub-dictionary
//     BoomerAMG { strongThreshold 0.25; coarsening HMIS; interpolation extendedI;
//                 smoother GaussSeidel; sweeps 1; truncation 4;
//                 aggressiveLevels 0; reuse 25; reuseIterationGrowth 1.5; }
// The hierarchy is the expensive part: it is kept for up to `reuse` solves
// while the matrix changes slowly (any fixed SPD preconditioner keeps CG
// convergent), and rebuilt early once a solve needs `reuseIterationGrowth`
// times the iterations of the first solve after the last rebuild.

#include "LinearSolver.hpp"

#include <memory>

namespace mps {

struct BoomerAMGSettings {
    double strongThreshold = 0.25;
    int coarsening = 10;      // hypre's coarsen type (HMIS)
    int interpolation = 6;    // hypre's interp type (extended+i)
    int relaxation = -1;      // forward Gauss-Seidel down, backward up (see smoothers)
    int sweeps = 1;
    int truncation = 4;       // interpolation entries per row (Pmax)
    int aggressiveLevels = 0;
    int printLevel = 0;       // hypre's own statistics (1: the hierarchy at each setup)
    int reuse = 25;
    double reuseIterationGrowth = 1.5;

    static BoomerAMGSettings read(const Dictionary& dict);
    std::string describe() const;
};

struct BoomerAMGStatistics {
    long setups = 0;
    double setupSeconds = 0, solveSeconds = 0;
};

class HypreBoomerAMGCG {
public:
    explicit HypreBoomerAMGCG(const BoomerAMGSettings& settings);
    ~HypreBoomerAMGCG();
    HypreBoomerAMGCG(const HypreBoomerAMGCG&) = delete;
    HypreBoomerAMGCG& operator=(const HypreBoomerAMGCG&) = delete;

    // CG to relative residual `target` in the 2-norm; returns the iterations.
    int solve(const SparseMatrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x, double target, int maxIter);

    const BoomerAMGStatistics& statistics() const { return stats_; }
    // The next solve builds a new hierarchy (the unknowns were renumbered).
    void discardHierarchy();

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    BoomerAMGSettings settings_;
    BoomerAMGStatistics stats_;
};

} // namespace mps
