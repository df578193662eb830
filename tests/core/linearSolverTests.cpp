// Each pressure solver on a symmetric positive definite Poisson matrix (the
// 5-point Laplacian with Dirichlet edges): it reaches its tolerance, agrees
// with CHOLMOD, warm-starts, and reports non-convergence.

#include "linearSolvers/LinearSolver.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace mps;

namespace {

SparseMatrix poisson(int n)
{
    std::vector<Eigen::Triplet<double>> t;
    auto id = [n](int i, int j) { return i + n * j; };
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            t.emplace_back(id(i, j), id(i, j), 4.0);
            if (i > 0) t.emplace_back(id(i, j), id(i - 1, j), -1.0);
            if (i < n - 1) t.emplace_back(id(i, j), id(i + 1, j), -1.0);
            if (j > 0) t.emplace_back(id(i, j), id(i, j - 1), -1.0);
            if (j < n - 1) t.emplace_back(id(i, j), id(i, j + 1), -1.0);
        }
    SparseMatrix A(n * n, n * n);
    A.setFromTriplets(t.begin(), t.end());
    return A;
}

std::unique_ptr<LinearSolver> solver(const std::string& text)
{
    // Solvers read their dictionary when built; it need not outlive them.
    Dictionary d = Dictionary::readString(text, "system/mpsSolution.solvers.p");
    return LinearSolver::New(d);
}

} // namespace

class EachSolver : public ::testing::TestWithParam<std::string> {};

TEST_P(EachSolver, ReachesToleranceAndAgreesWithCholmod)
{
    SparseMatrix A = poisson(40);
    Eigen::VectorXd b = Eigen::VectorXd::Random(A.rows());
    Eigen::VectorXd exact = Eigen::VectorXd::Zero(A.rows()), x = Eigen::VectorXd::Zero(A.rows());
    solver("solver CHOLMOD;")->solve(A, b, exact);
    SolverPerformance perf = solver(GetParam() + " tolerance 1e-9; maxIter 5000;")->solve(A, b, x);
    EXPECT_TRUE(perf.converged) << GetParam();
    EXPECT_LE(perf.finalResidual, 1e-9);
    EXPECT_NEAR(perf.initialResidual, 1.0, 1e-12);  // from x = 0
    EXPECT_LE((x - exact).norm() / exact.norm(), 1e-6);
    // Warm start from the answer: nothing left to do.
    SolverPerformance again = solver(GetParam() + " tolerance 1e-6;")->solve(A, b, x);
    EXPECT_LE(again.initialResidual, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(PressureSolvers, EachSolver,
                         ::testing::Values("solver PCG; preconditioner diagonal;",
                                           "solver PCG; preconditioner incompleteCholesky;",
                                           "solver PCG; preconditioner none;",
                                           "solver PBiCGStab; preconditioner diagonal;",
                                           "solver PBiCGStab; preconditioner incompleteLUT;",
                                           "solver CHOLMOD;"));

TEST(LinearSolver, TooFewIterationsIsReportedNotHidden)
{
    SparseMatrix A = poisson(40);
    Eigen::VectorXd b = Eigen::VectorXd::Ones(A.rows()), x = Eigen::VectorXd::Zero(A.rows());
    SolverPerformance perf = solver("solver PCG; tolerance 1e-10; maxIter 3;")->solve(A, b, x);
    EXPECT_FALSE(perf.converged);
    EXPECT_EQ(perf.iterations, 3);
    EXPECT_GT(perf.finalResidual, 1e-10);
}

TEST(LinearSolver, UnknownSolverListsTheValidNames)
{
    try {
        solver("solver GAMG;");
        FAIL();
    } catch (const FoamError& e) {
        std::string m = e.what();
        EXPECT_NE(m.find("Unknown solver type 'GAMG'"), std::string::npos) << m;
        EXPECT_NE(m.find("CHOLMOD\n    PBiCGStab\n    PCG"), std::string::npos) << m;
    }
}
