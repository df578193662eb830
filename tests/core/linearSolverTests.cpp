// Each pressure solver on a symmetric positive definite Poisson matrix (the
// 5-point Laplacian with Dirichlet edges): it reaches its tolerance, agrees
// with CHOLMOD, warm-starts, and reports non-convergence.

#include "linearSolvers/LinearSolver.hpp"

#include <gtest/gtest.h>

#include <algorithm>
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
                                           "solver CHOLMOD;",
                                           "solver PCG; preconditioner BoomerAMG;",
                                           "solver PCG; preconditioner { preconditioner BoomerAMG; "
                                           "smoother symmetricGaussSeidel; coarsening PMIS; reuse 1; }"));

namespace {

int iterations(const std::string& dict, int n)
{
    SparseMatrix A = poisson(n);
    Eigen::VectorXd b = Eigen::VectorXd::Ones(A.rows()), x = Eigen::VectorXd::Zero(A.rows());
    SolverPerformance perf = solver(dict + " tolerance 1e-8; maxIter 10000;")->solve(A, b, x);
    EXPECT_TRUE(perf.converged) << dict << " n " << n;
    return perf.iterations;
}

} // namespace

TEST(BoomerAMG, IterationsDoNotGrowWithTheGrid)
{
    // Multigrid's point: the iteration count of a Poisson solve is bounded
    // as the grid is refined, where Jacobi-preconditioned CG's doubles with
    // each halving of the spacing (measured: 5 and 6 against 73 and 297).
    const int amg40 = iterations("solver PCG; preconditioner BoomerAMG;", 40);
    const int amg160 = iterations("solver PCG; preconditioner BoomerAMG;", 160);
    const int jacobi40 = iterations("solver PCG; preconditioner diagonal;", 40);
    const int jacobi160 = iterations("solver PCG; preconditioner diagonal;", 160);
    std::cout << "iterations n = 40 / 160: BoomerAMG " << amg40 << " / " << amg160 << ", diagonal " << jacobi40
              << " / " << jacobi160 << '\n';
    EXPECT_LE(amg40, 12);
    EXPECT_LE(amg160, amg40 + 3);
    EXPECT_GT(jacobi160, 3 * jacobi40);
}

TEST(BoomerAMG, ReusedHierarchySolvesEachChangedMatrixExactly)
{
    // A hierarchy built for one matrix preconditions the next ones (the
    // pressure matrix of later steps); the answers must still be those of
    // each new matrix, and the hierarchy is rebuilt every `reuse` solves.
    auto amg = solver("solver PCG; preconditioner { preconditioner BoomerAMG; reuse 3; reuseIterationGrowth 100; } "
                      "tolerance 1e-10; maxIter 500;");
    auto direct = solver("solver CHOLMOD;");
    SparseMatrix A = poisson(30);
    Eigen::VectorXd b = Eigen::VectorXd::Random(A.rows()), x = Eigen::VectorXd::Zero(A.rows());
    for (int k = 0; k < 7; ++k) {
        for (int i = 0; i < A.outerSize(); ++i)
            for (SparseMatrix::InnerIterator it(A, i); it; ++it)
                if (it.row() == it.col()) it.valueRef() *= 1.02;  // a slowly changing diagonal
        Eigen::VectorXd exact = Eigen::VectorXd::Zero(A.rows());
        direct->solve(A, b, exact);
        SolverPerformance perf = amg->solve(A, b, x);
        EXPECT_TRUE(perf.converged) << "solve " << k;
        EXPECT_LE((x - exact).norm() / exact.norm(), 1e-8) << "solve " << k;
    }
    EXPECT_NE(amg->summary().find("3 hierarchy setups"), std::string::npos) << amg->summary();  // solves 1, 4, 7
}

namespace {

// The same matrix with each row's diagonal moved to the front, the layout
// the pressure assembly writes for BoomerAMG (hypre then reads it in place).
SparseMatrix diagonalFirst(const SparseMatrix& A)
{
    SparseMatrix D = A;
    for (Eigen::Index i = 0; i < D.outerSize(); ++i) {
        int* inner = D.innerIndexPtr() + D.outerIndexPtr()[i];
        double* val = D.valuePtr() + D.outerIndexPtr()[i];
        const int len = D.outerIndexPtr()[i + 1] - D.outerIndexPtr()[i];
        for (int k = len - 1; k > 0; --k)
            if (inner[k] == i) {
                std::rotate(inner, inner + k, inner + k + 1);
                std::rotate(val, val + k, val + k + 1);
                break;
            }
    }
    return D;
}

} // namespace

TEST(BoomerAMG, MatrixReadInPlaceGivesTheCopiedMatrixsAnswer)
{
    // With the diagonal first, hypre reads the caller's arrays in place; in
    // any other layout it copies them (and puts the diagonal first). Both
    // must be the same operator: the same iterations and the same answer to
    // round-off (the rows are summed in another order) over solves with a
    // changing matrix and a reused hierarchy; the other solvers accept the
    // layout too.
    SparseMatrix A = poisson(30);
    ASSERT_NE(A.innerIndexPtr()[A.outerIndexPtr()[5]], 5);  // sorted: the diagonal is not first
    const std::string dict = "solver PCG; preconditioner { preconditioner BoomerAMG; reuse 3; } tolerance 1e-10;";
    auto copied = solver(dict), inPlace = solver(dict);
    Eigen::VectorXd b = Eigen::VectorXd::Random(A.rows());
    Eigen::VectorXd x1 = Eigen::VectorXd::Zero(A.rows()), x2 = x1;
    for (int k = 0; k < 4; ++k) {
        for (int i = 0; i < A.outerSize(); ++i)
            for (SparseMatrix::InnerIterator it(A, i); it; ++it)
                if (it.row() == it.col()) it.valueRef() *= 1.05;
        const SparseMatrix D = diagonalFirst(A);
        SolverPerformance p1 = copied->solve(A, b, x1), p2 = inPlace->solve(D, b, x2);
        EXPECT_TRUE(p1.converged && p2.converged) << "solve " << k;
        EXPECT_EQ(p1.iterations, p2.iterations) << "solve " << k;
        EXPECT_LE((x1 - x2).norm() / x1.norm(), 1e-10) << "solve " << k;  // measured 3e-13 to 2e-12
    }
    Eigen::VectorXd x3 = Eigen::VectorXd::Zero(A.rows());
    EXPECT_TRUE(solver("solver PCG; preconditioner diagonal; tolerance 1e-10;")->solve(diagonalFirst(A), b, x3).converged);
    EXPECT_LE((x3 - x1).norm() / x1.norm(), 1e-8);
}

namespace {

// The solver dictionary is refused with a message holding each of `words`.
void expectRefused(const std::string& dict, const std::vector<std::string>& words)
{
    try {
        solver(dict);
        ADD_FAILURE() << "accepted: " << dict;
    } catch (const FoamError& e) {
        const std::string m = e.what();
        for (const auto& w : words) EXPECT_NE(m.find(w), std::string::npos) << w << " not in: " << m;
    }
}

} // namespace

TEST(BoomerAMG, BadKnobNamesTheKeyAndTheValidChoices)
{
    expectRefused("solver PCG; preconditioner { preconditioner BoomerAMG; smoother chebyshev; }",
                  {"smoother", "symmetricGaussSeidel"});
    expectRefused("solver PCG; preconditioner { preconditioner BoomerAMG; strongThreshold 1.5; }",
                  {"strongThreshold", "[0, 1)"});
}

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
