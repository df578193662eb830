#include "HypreBoomerAMG.hpp"
#include "dictionary/FoamError.hpp"

#include <HYPRE.h>
#include <HYPRE_IJ_mv.h>
#include <HYPRE_krylov.h>
#include <HYPRE_parcsr_ls.h>
#include <_hypre_parcsr_mv.h>
#include <mpi.h>

#include <chrono>
#include <map>
#include <numeric>
#include <sstream>
#include <vector>

namespace mps {

namespace {

// hypre is built with MPI: a serial run is a singleton MPI process, started
// once, on first use, and finalised at exit.
class HypreRuntime {
public:
    static void require() { static HypreRuntime runtime; }
private:
    HypreRuntime()
    {
        int started = 0;
        MPI_Initialized(&started);
        if (!started && MPI_Init(nullptr, nullptr) != MPI_SUCCESS)
            throw FoamError("BoomerAMG: MPI_Init failed (hypre needs MPI even on one process)");
        owner_ = !started;
        HYPRE_Init();
    }
    ~HypreRuntime()
    {
        HYPRE_Finalize();
        int finished = 0;
        MPI_Finalized(&finished);
        if (owner_ && !finished) MPI_Finalize();
    }
    bool owner_ = false;
};

HYPRE_Int keepHierarchy(HYPRE_Solver, HYPRE_Matrix, HYPRE_Vector, HYPRE_Vector) { return 0; }

int codeOf(const Dictionary& dict, const char* key, const std::map<std::string, int>& codes, const std::string& def)
{
    std::vector<std::string> names;
    for (const auto& [name, code] : codes) names.push_back(name);
    return codes.at(dict.getWordOf(key, names, def));
}

const std::map<std::string, int> coarsenings{{"CLJP", 0}, {"Falgout", 6}, {"PMIS", 8}, {"HMIS", 10}};
const std::map<std::string, int> interpolations{{"classical", 0}, {"direct", 3}, {"multipass", 4},
                                                {"extendedI", 6}, {"standard", 8}};
// Symmetric smoothers only (the V-cycle must be an SPD preconditioner for CG)
// that read the current matrix's diagonal at each cycle: the l1 and Chebyshev
// smoothers keep data from the setup and diverge when a reused hierarchy
// meets rows that changed (a particle leaving the surface).
// GaussSeidel: forward sweeps going down, backward coming up (a symmetric
// cycle at half the cost of symmetric sweeps at every level).
constexpr int forwardBackwardGS = -1;
const std::map<std::string, int> smoothers{{"jacobi", 0}, {"symmetricGaussSeidel", 6}, {"GaussSeidel", forwardBackwardGS}};

std::string nameOf(const std::map<std::string, int>& codes, int code)
{
    for (const auto& [name, c] : codes)
        if (c == code) return name;
    return std::to_string(code);
}

} // namespace

BoomerAMGSettings BoomerAMGSettings::read(const Dictionary& dict)
{
    BoomerAMGSettings s;
    s.strongThreshold = dict.getCheckedOrDefault<double>("strongThreshold", s.strongThreshold,
                                                         [](const double& v) { return v >= 0 && v < 1; },
                                                         "strongThreshold must be in [0, 1); 0.25 suits 2D");
    s.coarsening = codeOf(dict, "coarsening", coarsenings, "HMIS");
    s.interpolation = codeOf(dict, "interpolation", interpolations, "extendedI");
    s.relaxation = codeOf(dict, "smoother", smoothers, "GaussSeidel");
    const auto positive = [](const int& v) { return v > 0; };
    const auto nonNegative = [](const int& v) { return v >= 0; };
    s.sweeps = dict.getCheckedOrDefault<int>("sweeps", s.sweeps, positive, "sweeps must be > 0");
    s.truncation = dict.getCheckedOrDefault<int>("truncation", s.truncation, nonNegative,
                                                 "truncation (interpolation entries per row, 0 for none) must be >= 0");
    s.aggressiveLevels = dict.getCheckedOrDefault<int>("aggressiveLevels", s.aggressiveLevels, nonNegative,
                                                       "aggressiveLevels must be >= 0");
    s.printLevel = dict.getCheckedOrDefault<int>("printLevel", 0, [](const int& v) { return v >= 0 && v <= 3; },
                                                 "printLevel (hypre's statistics, 0 none, 1 the hierarchy) must be in [0, 3]");
    s.reuse = dict.getCheckedOrDefault<int>("reuse", s.reuse, positive,
                                            "reuse (solves per multigrid hierarchy, 1 rebuilds every step) must be > 0");
    s.reuseIterationGrowth = dict.getCheckedOrDefault<double>(
        "reuseIterationGrowth", s.reuseIterationGrowth, [](const double& v) { return v >= 1; },
        "reuseIterationGrowth must be >= 1");
    return s;
}

std::string BoomerAMGSettings::describe() const
{
    std::ostringstream os;
    os << "BoomerAMG (" << nameOf(coarsenings, coarsening) << ", " << nameOf(interpolations, interpolation) << ", "
       << nameOf(smoothers, relaxation) << " x" << sweeps << ", strongThreshold " << strongThreshold << ", truncation "
       << truncation << ", aggressiveLevels " << aggressiveLevels << ", hierarchy reused for up to " << reuse
       << " solves)";
    return os.str();
}

namespace {

// Every row holds its diagonal first: hypre's layout, which its smoothers
// and coarsening read without a search.
bool diagonalFirst(const SparseMatrix& A)
{
    const int* outer = A.outerIndexPtr();
    const int* inner = A.innerIndexPtr();
    for (Eigen::Index i = 0; i < A.rows(); ++i)
        if (outer[i] == outer[i + 1] || inner[outer[i]] != i) return false;
    return true;
}

// hypre's ParCSR matrix over A's own arrays (one process: every column is in
// the diagonal block), so the pressure matrix is held once, not twice.
hypre_ParCSRMatrix* viewOf(const SparseMatrix& A)
{
    const auto n = static_cast<HYPRE_BigInt>(A.rows());
    HYPRE_BigInt starts[2] = {0, n};
    hypre_ParCSRMatrix* M =
        hypre_ParCSRMatrixCreate(MPI_COMM_SELF, n, n, starts, starts, 0, static_cast<HYPRE_Int>(A.nonZeros()), 0);
    hypre_CSRMatrix* diag = hypre_ParCSRMatrixDiag(M);
    hypre_CSRMatrixI(diag) = const_cast<HYPRE_Int*>(A.outerIndexPtr());
    hypre_CSRMatrixJ(diag) = const_cast<HYPRE_Int*>(A.innerIndexPtr());
    hypre_CSRMatrixData(diag) = const_cast<HYPRE_Real*>(A.valuePtr());
    hypre_CSRMatrixSetDataOwner(diag, 0);
    hypre_CSRMatrixInitialize(hypre_ParCSRMatrixOffd(M));  // no columns: its row pointers, all zero
    hypre_ParCSRMatrixSetNumNonzeros(M);
    return M;
}

void releaseView(hypre_ParCSRMatrix* M)
{
    // hypre frees a matrix's row pointers even when it does not own the data.
    hypre_CSRMatrix* diag = hypre_ParCSRMatrixDiag(M);
    hypre_CSRMatrixI(diag) = nullptr;
    hypre_CSRMatrixJ(diag) = nullptr;
    hypre_CSRMatrixData(diag) = nullptr;
    hypre_ParCSRMatrixDestroy(M);
}

} // namespace

struct HypreBoomerAMGCG::Impl {
    HYPRE_Solver amg = nullptr, pcg = nullptr;
    // Only the current matrix is kept: BoomerAMG's solve takes its finest
    // level from the matrix it is given, the coarse levels are its own. It
    // is a view of the caller's arrays when they have hypre's layout, else a copy.
    hypre_ParCSRMatrix* view = nullptr;
    HYPRE_IJMatrix current = nullptr;
    HYPRE_IJVector b = nullptr, x = nullptr;
    HYPRE_Int n = -1;
    std::vector<HYPRE_Int> rows, lengths, zeros;
    int solvesSinceSetup = 0, firstIterations = 0, lastIterations = 0;
    bool discarded = false;

    ~Impl()
    {
        if (pcg) HYPRE_ParCSRPCGDestroy(pcg);
        if (amg) HYPRE_BoomerAMGDestroy(amg);
        dropMatrix();
        if (b) HYPRE_IJVectorDestroy(b);
        if (x) HYPRE_IJVectorDestroy(x);
    }

    void dropMatrix()
    {
        if (view) releaseView(view);
        if (current) HYPRE_IJMatrixDestroy(current);
        view = nullptr;
        current = nullptr;
    }

    HYPRE_ParCSRMatrix matrixOf(const SparseMatrix& A)
    {
        dropMatrix();
        if (diagonalFirst(A)) {
            view = viewOf(A);
            return reinterpret_cast<HYPRE_ParCSRMatrix>(view);
        }
        current = copy(A);
        HYPRE_ParCSRMatrix pA;
        HYPRE_IJMatrixGetObject(current, reinterpret_cast<void**>(&pA));
        return pA;
    }

    void resize(HYPRE_Int size)
    {
        if (size == n) return;
        for (HYPRE_IJVector* v : {&b, &x}) {
            if (*v) HYPRE_IJVectorDestroy(*v);
            HYPRE_IJVectorCreate(MPI_COMM_SELF, 0, size - 1, v);
            HYPRE_IJVectorSetObjectType(*v, HYPRE_PARCSR);
            HYPRE_IJVectorInitialize(*v);
        }
        rows.resize(static_cast<std::size_t>(size));
        std::iota(rows.begin(), rows.end(), 0);
        lengths.resize(static_cast<std::size_t>(size));
        zeros.assign(static_cast<std::size_t>(size), 0);
        n = size;
        solvesSinceSetup = 0;
    }

    // A copy of A in hypre's storage (one process: every column is "diagonal block").
    HYPRE_IJMatrix copy(const SparseMatrix& A)
    {
        const int* outer = A.outerIndexPtr();
        for (HYPRE_Int i = 0; i < n; ++i) lengths[static_cast<std::size_t>(i)] = outer[i + 1] - outer[i];
        HYPRE_IJMatrix M;
        HYPRE_IJMatrixCreate(MPI_COMM_SELF, 0, n - 1, 0, n - 1, &M);
        HYPRE_IJMatrixSetObjectType(M, HYPRE_PARCSR);
        HYPRE_IJMatrixSetDiagOffdSizes(M, lengths.data(), zeros.data());
        HYPRE_IJMatrixInitialize(M);
        HYPRE_IJMatrixSetValues(M, n, lengths.data(), rows.data(), A.innerIndexPtr(), A.valuePtr());
        HYPRE_IJMatrixAssemble(M);
        return M;
    }
};

HypreBoomerAMGCG::HypreBoomerAMGCG(const BoomerAMGSettings& settings) : impl_(std::make_unique<Impl>()), settings_(settings)
{
    HypreRuntime::require();
}

HypreBoomerAMGCG::~HypreBoomerAMGCG() = default;

int HypreBoomerAMGCG::solve(const SparseMatrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x, double target,
                            int maxIter)
{
    if (!A.isCompressed()) throw FoamError("BoomerAMG: the pressure matrix must be in compressed storage");
    Impl& m = *impl_;
    const auto n = static_cast<HYPRE_Int>(A.rows());
    m.resize(n);
    HYPRE_ParCSRMatrix pA = m.matrixOf(A);

    HYPRE_IJVectorSetValues(m.b, n, m.rows.data(), b.data());
    HYPRE_IJVectorSetValues(m.x, n, m.rows.data(), x.data());
    HYPRE_IJVectorAssemble(m.b);
    HYPRE_IJVectorAssemble(m.x);
    HYPRE_ParVector pb, px;
    HYPRE_IJVectorGetObject(m.b, reinterpret_cast<void**>(&pb));
    HYPRE_IJVectorGetObject(m.x, reinterpret_cast<void**>(&px));

    const bool rebuild = !m.amg || m.discarded || m.solvesSinceSetup >= settings_.reuse ||
                         m.lastIterations > settings_.reuseIterationGrowth * std::max(m.firstIterations, 1);
    if (rebuild) {
        auto t0 = std::chrono::steady_clock::now();
        if (m.pcg) HYPRE_ParCSRPCGDestroy(m.pcg);
        if (m.amg) HYPRE_BoomerAMGDestroy(m.amg);
        HYPRE_BoomerAMGCreate(&m.amg);
        HYPRE_BoomerAMGSetPrintLevel(m.amg, settings_.printLevel);
        HYPRE_BoomerAMGSetMaxIter(m.amg, 1);
        HYPRE_BoomerAMGSetTol(m.amg, 0.0);
        HYPRE_BoomerAMGSetStrongThreshold(m.amg, settings_.strongThreshold);
        HYPRE_BoomerAMGSetCoarsenType(m.amg, settings_.coarsening);
        HYPRE_BoomerAMGSetInterpType(m.amg, settings_.interpolation);
        HYPRE_BoomerAMGSetPMaxElmts(m.amg, settings_.truncation);
        HYPRE_BoomerAMGSetAggNumLevels(m.amg, settings_.aggressiveLevels);
        if (settings_.relaxation == forwardBackwardGS) {
            HYPRE_BoomerAMGSetCycleRelaxType(m.amg, 3, 1);
            HYPRE_BoomerAMGSetCycleRelaxType(m.amg, 4, 2);
        } else {
            HYPRE_BoomerAMGSetRelaxType(m.amg, settings_.relaxation);
        }
        HYPRE_BoomerAMGSetCycleRelaxType(m.amg, 9, 3);  // Gaussian elimination on the coarsest level
        HYPRE_BoomerAMGSetNumSweeps(m.amg, settings_.sweeps);
        HYPRE_BoomerAMGSetup(m.amg, pA, pb, px);
        HYPRE_ParCSRPCGCreate(MPI_COMM_SELF, &m.pcg);
        HYPRE_PCGSetTwoNorm(m.pcg, 1);
        // Convergence is judged by LinearSolver from the true residual: hypre
        // checks it too, not only the recursively updated one.
        HYPRE_PCGSetRecomputeResidual(m.pcg, 1);
        HYPRE_PCGSetPrecond(m.pcg, reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSolve),
                            reinterpret_cast<HYPRE_PtrToSolverFcn>(keepHierarchy), m.amg);
        m.solvesSinceSetup = 0;
        m.discarded = false;
        ++stats_.setups;
        stats_.setupSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    auto t0 = std::chrono::steady_clock::now();
    HYPRE_PCGSetTol(m.pcg, target);
    HYPRE_PCGSetMaxIter(m.pcg, maxIter);
    HYPRE_ParCSRPCGSetup(m.pcg, pA, pb, px);
    HYPRE_ParCSRPCGSolve(m.pcg, pA, pb, px);
    HYPRE_ClearAllErrors();  // non-convergence is judged by LinearSolver from the true residual
    HYPRE_Int iterations = 0;
    HYPRE_PCGGetNumIterations(m.pcg, &iterations);
    HYPRE_IJVectorGetValues(m.x, n, m.rows.data(), x.data());
    stats_.solveSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    if (m.solvesSinceSetup == 0) m.firstIterations = iterations;
    m.lastIterations = iterations;
    ++m.solvesSinceSetup;
    return iterations;
}

void HypreBoomerAMGCG::discardHierarchy()
{
    impl_->discarded = true;
}

} // namespace mps
