// MPS operators against analytic fields, on a square lattice and on a
// randomly perturbed one (OpenMps issue #43: lattice-only tests miss the
// errors of a disordered layout).

#include "mpsOperators/LaplacianScheme.hpp"
#include "mpsOperators/Operators.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace mps;

namespace {

constexpr double l0 = 0.01;
constexpr int N = 31;  // N × N lattice

struct Layout {
    std::vector<double> x, y;
    std::vector<std::size_t> interior;  // particles whose support is full for re = 4 l0
};

Layout lattice(double perturbation, unsigned seed = 7)
{
    Layout L;
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> d(-perturbation, perturbation);
    for (int j = 0; j < N; ++j)
        for (int i = 0; i < N; ++i) {
            L.x.push_back(i * l0 + d(gen) * l0);
            L.y.push_back(j * l0 + d(gen) * l0);
            if (i >= 6 && i < N - 6 && j >= 6 && j < N - 6) L.interior.push_back(L.x.size() - 1);
        }
    return L;
}

NeighbourList neighbours(const Layout& L, double re)
{
    NeighbourList nl;
    nl.build(L.x, L.y, L.x.size(), re);
    return nl;
}

struct Stats {
    double maxAbs = 0, rms = 0;
};

template<class F> Stats errorOver(const Layout& L, F err)
{
    Stats s;
    for (std::size_t i : L.interior) {
        double e = err(i);
        s.maxAbs = std::max(s.maxAbs, std::abs(e));
        s.rms += e * e;
    }
    s.rms = std::sqrt(s.rms / L.interior.size());
    return s;
}

} // namespace

TEST(Kernel, LatticeConstantsMatchHandComputation)
{
    // re = 2.1 l0: 4 neighbours at l0 (W = 1.1), 4 at √2 l0, 4 at 2 l0 (W = 0.05).
    LatticeConstants c = latticeConstants(l0, 2.1 * l0);
    double expected = 4 * 1.1 + 4 * (2.1 / std::sqrt(2.0) - 1) + 4 * 0.05;
    EXPECT_NEAR(c.n0, expected, 1e-12);
    EXPECT_EQ(c.N0, 12);
    LatticeConstants c4 = latticeConstants(l0, 4.0 * l0);
    EXPECT_GT(c4.lambda, l0 * l0);
    EXPECT_LT(c4.lambda, 16 * l0 * l0);
}

TEST(Kernel, CoincidentParticlesStayFinite)
{
    std::vector<double> x{0.0, 0.0, l0}, y{0.0, 0.0, 0.0}, n(3), gx(3), gy(3), phi{1, 2, 3};
    NeighbourList nl;
    nl.build(x, y, 3, 2.1 * l0);
    numberDensity(x, y, nl, 3, 2.1 * l0, n);
    gradient(x, y, phi, nl, 3, 2.1 * l0, 6.5, gx, gy);
    for (int i = 0; i < 3; ++i) {
        EXPECT_TRUE(std::isfinite(n[i]));
        EXPECT_TRUE(std::isfinite(gx[i]) && std::isfinite(gy[i]));
    }
    EXPECT_LE(n[0], 2.1 / kernelGuardFraction + 1.2);  // capped, not infinite
}

TEST(Kernel, NumberDensityOfInteriorLatticeParticleIsN0)
{
    Layout L = lattice(0.0);
    const double re = 2.1 * l0;
    NeighbourList nl = neighbours(L, re);
    std::vector<double> n(L.x.size());
    numberDensity(L.x, L.y, nl, L.x.size(), re, n);
    double n0 = latticeConstants(l0, re).n0;
    for (std::size_t i : L.interior) EXPECT_NEAR(n[i], n0, 1e-9 * n0);
}

// Bounds: exact to round-off on the lattice (the MPS operators are exact there
// for these fields). On the lattice perturbed uniformly by ±10 % of l0 the
// operators are not consistent; measured relative RMS / max (seed 7): gradient
// 0.073 / 0.176, Laplacian 0.188 / 0.657, divergence 0.045 / 0.134. The bounds
// below leave about 35 % margin over those.
struct OperatorCase {
    double perturbation, gradRms, gradMax, lapRms, lapMax, divRms, divMax;
};

class OperatorAccuracy : public ::testing::TestWithParam<OperatorCase> {};

TEST_P(OperatorAccuracy, GradientOfLinearField)
{
    const OperatorCase c = GetParam();
    Layout L = lattice(c.perturbation);
    const double re = 2.1 * l0, n0 = latticeConstants(l0, re).n0;
    NeighbourList nl = neighbours(L, re);
    std::vector<double> phi(L.x.size()), gx(L.x.size()), gy(L.x.size());
    const double a = 3.0, b = -2.0;  // ∇φ = (3, -2)
    for (std::size_t i = 0; i < phi.size(); ++i) phi[i] = a * L.x[i] + b * L.y[i] + 5.0;
    gradient(L.x, L.y, phi, nl, L.x.size(), re, n0, gx, gy);
    const double g = std::hypot(a, b);
    Stats s = errorOver(L, [&](std::size_t i) { return std::hypot(gx[i] - a, gy[i] - b) / g; });
    std::printf("gradient, perturbation %.2f l0: relative RMS %.4f, max %.4f\n", c.perturbation, s.rms, s.maxAbs);
    EXPECT_LE(s.rms, c.gradRms);
    EXPECT_LE(s.maxAbs, c.gradMax);
}

// The Laplacian the solver uses (viscous term and pressure matrix), for each scheme.
Stats laplacianError(const Layout& L, const std::string& scheme)
{
    const double re = 4.0 * l0;
    auto lap = LaplacianScheme::New(Dictionary::readString("laplacianScheme " + scheme + ";", "system/mpsSchemes"), l0, re);
    NeighbourList nl = neighbours(L, re);
    std::vector<double> phi(L.x.size()), out(L.x.size());
    for (std::size_t i = 0; i < phi.size(); ++i) phi[i] = L.x[i] * L.x[i] + 2.0 * L.y[i] * L.y[i];  // ∇²φ = 6
    lap->apply(L.x, L.y, nl, L.x.size(), phi, out);
    return errorOver(L, [&](std::size_t i) { return (out[i] - 6.0) / 6.0; });
}

TEST_P(OperatorAccuracy, LaplacianOfQuadraticField)
{
    const OperatorCase c = GetParam();
    Layout L = lattice(c.perturbation);
    Stats s = laplacianError(L, "standard");
    std::printf("laplacian, perturbation %.2f l0: relative RMS %.4f, max %.4f\n", c.perturbation, s.rms, s.maxAbs);
    EXPECT_LE(s.rms, c.lapRms);
    EXPECT_LE(s.maxAbs, c.lapMax);
}

// The standard scheme is the paper's 2D/(n0 λ) Σ φ_ij W_ij, term for term.
TEST(LaplacianScheme, StandardIsThePapersFormula)
{
    const double re = 4.0 * l0;
    LatticeConstants k = latticeConstants(l0, re);
    auto lap = LaplacianScheme::New(Dictionary::readString("", "system/mpsSchemes"), l0, re);
    for (double r : {0.7 * l0, l0, 2.5 * l0, 3.9 * l0})
        EXPECT_NEAR(lap->coefficient(r), 2 * dimension / (k.n0 * k.lambda) * weight(r, re), 1e-9 * lap->coefficient(r));
}

TEST_P(OperatorAccuracy, DivergenceOfLinearVelocity)
{
    const OperatorCase c = GetParam();
    Layout L = lattice(c.perturbation);
    const double re = 2.1 * l0, n0 = latticeConstants(l0, re).n0;
    NeighbourList nl = neighbours(L, re);
    std::vector<double> u(L.x.size()), v(L.x.size()), div(L.x.size());
    for (std::size_t i = 0; i < u.size(); ++i) {
        u[i] = 2.0 * L.x[i] + 0.5 * L.y[i];
        v[i] = 1.0 * L.y[i] - 0.3 * L.x[i];
    }  // ∇·u = 3
    divergence(L.x, L.y, u, v, nl, L.x.size(), re, n0, div);
    Stats s = errorOver(L, [&](std::size_t i) { return (div[i] - 3.0) / 3.0; });
    std::printf("divergence, perturbation %.2f l0: relative RMS %.4f, max %.4f\n", c.perturbation, s.rms, s.maxAbs);
    EXPECT_LE(s.rms, c.divRms);
    EXPECT_LE(s.maxAbs, c.divMax);
}

INSTANTIATE_TEST_SUITE_P(Layouts, OperatorAccuracy,
                         ::testing::Values(OperatorCase{0.0, 1e-10, 1e-10, 1e-10, 1e-10, 1e-10, 1e-10},
                                           OperatorCase{0.1, 0.10, 0.25, 0.25, 0.90, 0.07, 0.20}),
                         [](const auto& info) { return info.param.perturbation == 0 ? "lattice" : "perturbed10pc"; });

TEST(NeighbourList, RowsHoldExactlyThePairsWithinTheRadiusAndTheNearTierItsOwn)
{
    // A disordered cloud: every row must hold exactly the particles within
    // the radius (no slack, no miss), in index order; the near tier exactly
    // those within its radius, served to queries up to its `serves` radius.
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.0, 0.3);
    std::vector<double> x(2000), y(2000);
    for (std::size_t i = 0; i < x.size(); ++i) { x[i] = u(rng); y[i] = u(rng); }
    const double R = 0.025, r = 0.012, serves = 0.010;
    mps::NeighbourList nl;
    nl.build(x, y, 1500, R);
    nl.buildNear(x, y, r, serves);
    ASSERT_EQ(nl.rows(), 1500u);
    for (std::size_t i = 0; i < nl.rows(); ++i) {
        std::vector<int> far, near;
        for (std::size_t j = 0; j < x.size(); ++j) {
            const double d2 = (x[j] - x[i]) * (x[j] - x[i]) + (y[j] - y[i]) * (y[j] - y[i]);
            if (j == i) continue;
            if (d2 < R * R) far.push_back(static_cast<int>(j));
            if (d2 < r * r) near.push_back(static_cast<int>(j));
        }
        ASSERT_EQ(std::vector<int>(nl.begin(i), nl.end(i)), far) << "row " << i;
        const auto n = nl.row(i, serves);
        ASSERT_EQ(std::vector<int>(n.first, n.last), near) << "near row " << i;
        const auto f = nl.row(i, serves * 1.01);  // beyond what the tier serves: the full row
        ASSERT_EQ(f.first, nl.begin(i));
    }
    nl.build(x, y, 1500, R);  // a rebuild discards the near tier
    EXPECT_EQ(nl.row(0, serves).first, nl.begin(0));
}
