#include "LinearSolver.hpp"

#include <algorithm>

namespace mps {

LinearSolver::LinearSolver(const Dictionary& dict, std::string name)
    : tolerance_(dict.getCheckedOrDefault<double>("tolerance", 1e-8, [](const double& v) { return v > 0 && v < 1; },
                                                  "tolerance must be in (0, 1)")),
      relTol_(dict.getCheckedOrDefault<double>("relTol", 0.0, [](const double& v) { return v >= 0 && v < 1; },
                                               "relTol must be in [0, 1)")),
      maxIter_(dict.getCheckedOrDefault<int>("maxIter", 1000, [](const int& v) { return v > 0; }, "maxIter must be > 0")),
      name_(std::move(name))
{
}

std::unique_ptr<LinearSolver> LinearSolver::New(const Dictionary& dict)
{
    std::string type = dict.get<std::string>("solver");
    return Table::New("solver", type, dict.entry("solver").where(), dict);
}

SolverPerformance LinearSolver::solve(const SparseMatrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x)
{
    SolverPerformance perf;
    perf.solver = name_;
    double bnorm = b.norm();
    if (bnorm == 0) {
        x.setZero();
        perf.converged = true;
        return perf;
    }
    perf.initialResidual = residual(A, b, x) / bnorm;
    double target = std::max(tolerance_, relTol_ * perf.initialResidual);
    if (perf.initialResidual <= target) {
        perf.finalResidual = perf.initialResidual;
        perf.converged = true;
        return perf;
    }
    perf.iterations = iterate(A, b, x, target);
    perf.finalResidual = residual(A, b, x) / bnorm;
    // A direct solve is judged by the residual it reached, with a little slack for round-off.
    perf.converged = x.allFinite() && perf.finalResidual <= std::max(target, 1e-10) * 1.0001;
    return perf;
}

double LinearSolver::residual(const SparseMatrix& A, const Eigen::VectorXd& b, const Eigen::VectorXd& x)
{
    r_.resize(b.size());
    r_.noalias() = A * x;
    r_ -= b;
    return r_.norm();
}

} // namespace mps
