#include "BlockParticles.hpp"
#include "MemoryBudget.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

namespace mps {

namespace {

// Beyond this many l0 along one side the lattice indices would overflow
// long before memory runs out: no 2D case of this code comes near it.
constexpr double maxCellsAlongSide = 1e9;

std::string str(double v)
{
    std::ostringstream os;
    os.precision(12);
    os << v;
    return os.str();
}

struct Lattice {
    double l0;
    Vector origin;
    double x(long i) const { return origin.x + static_cast<double>(i) * l0; }
    double y(long j) const { return origin.y + static_cast<double>(j) * l0; }
};

// The tank of the dictionary, checked, with its sides rounded to whole l0.
struct TankSpec {
    double l0 = 0;
    Vector min, max;
    bool roof = true;
    int wallLayers = 1, dummyLayers = 2;
    long nx = 0, ny = 0;
    double eps = 0;
    long jFluidMax() const { return roof ? ny - 1 : ny; }
};

// Fluid lattice points must lie strictly inside the tank, so a side needs at
// least 2 l0; min must lie below max.
long cellsAlong(const Dictionary& tank, double lo, double hi, double l0, const char* axis, const char* what, bool warn)
{
    const std::string minKey = std::string("min.") + axis, maxKey = std::string("max.") + axis;
    const double length = hi - lo;
    if (!(length > 0))
        throw FoamError("Tank " + std::string(what) + " in " + tank.name() + " is " + str(length) + " m: " + maxKey + " (" + str(hi) +
                        ") must be greater than " + minKey + " (" + str(lo) + ")\n  Fix min and max of the tank (at " +
                        tank.entry("max").where() + ")");
    double n = length / l0;
    if (!(n < maxCellsAlongSide))
        throw FoamError("Tank " + std::string(what) + " " + str(length) + " m in " + tank.name() + " is " + str(n) +
                        " l0 (l0 = " + str(l0) + " m): l0 is far too small for the tank\n  Use a larger l0.");
    long r = std::lround(n);
    if (r < 2)
        throw FoamError("Tank " + std::string(what) + " " + str(length) + " m in " + tank.name() +
                        " is smaller than 2 l0 (l0 = " + str(l0) +
                        " m): no fluid particle fits inside\n  Use a smaller l0 or a larger tank.");
    // A quick coarse run of a case made for a finer l0 should still start:
    // the tank is rounded to the nearest whole number of l0, and the log says so.
    if (warn && std::abs(n - static_cast<double>(r)) > 1e-6 * n)
        std::cout << "--> Warning: tank " << what << " " << length << " m in " << tank.name()
                  << " is not a whole number of l0 = " << l0 << " m; using " << static_cast<double>(r) * l0 << " m ("
                  << r << " l0)\n";
    return r;
}

// warn: log the rounding of the sides (once, when generating).
TankSpec readTank(const Dictionary& dict, bool warn)
{
    TankSpec t;
    t.l0 = dict.getChecked<double>("l0", [](const double& v) { return v > 0 && std::isfinite(v); },
                                   "l0 must be > 0 and finite");
    const Dictionary& tank = dict.subDict("tank");
    t.min = tank.get<Vector>("min");
    t.max = tank.get<Vector>("max");
    t.roof = tank.getOrDefault<bool>("roof", true);
    t.wallLayers = tank.getCheckedOrDefault<int>("wallLayers", 1, [](const int& v) { return v >= 1; },
                                                 "wallLayers must be >= 1");
    t.dummyLayers = tank.getCheckedOrDefault<int>("dummyLayers", 2, [](const int& v) { return v >= 0; },
                                                  "dummyLayers must be >= 0");
    t.nx = cellsAlong(tank, t.min.x, t.max.x, t.l0, "x", "width", warn);
    t.ny = cellsAlong(tank, t.min.y, t.max.y, t.l0, "y", "height", warn);
    t.max.x = t.min.x + static_cast<double>(t.nx) * t.l0;
    t.max.y = t.min.y + static_cast<double>(t.ny) * t.l0;
    t.eps = 1e-6 * t.l0;
    return t;
}

// Optional `surfaceElevation { amplitude a; mode m; }` of a fluid block: its
// top becomes max.y + eta(x), eta = a cos(m pi (x - min.x)/(max.x - min.x)),
// the linear standing wave of mode m between walls at the block's sides. It
// starts a free-decay test from a known mode shape at rest.
struct SurfaceElevation {
    double amplitude = 0;
    int mode = 1;
    double x0 = 0, length = 1;
    bool active() const { return amplitude != 0; }
    double at(double x) const { return active() ? amplitude * std::cos(mode * M_PI * (x - x0) / length) : 0.0; }
};

// A fluid block, checked against itself and the (rounded) tank.
struct Block {
    Vector min, max;
    SurfaceElevation eta;
};

// The elevation must leave water in every column and, under a roof, stay inside the tank.
SurfaceElevation readSurfaceElevation(const Dictionary& b, const Block& k, const TankSpec& t)
{
    SurfaceElevation s;
    if (!b.found("surfaceElevation")) return s;
    if (!b.isDict("surfaceElevation"))
        throw FoamError("'surfaceElevation' of fluid block " + b.name() +
                        " must be a dictionary { amplitude <m>; mode <n>; }\n  at " + b.entry("surfaceElevation").where());
    const Dictionary& d = b.subDict("surfaceElevation");
    const double depth = k.max.y - k.min.y;
    const double headroom = t.roof ? t.max.y - k.max.y : 1e300;
    const double limit = std::min(depth, headroom);
    s.amplitude = d.getChecked<double>(
        "amplitude", [&](const double& a) { return std::isfinite(a) && std::abs(a) < limit; },
        "|amplitude| must be below the block's depth (" + str(depth) + " m)" +
            (t.roof ? " and the room under the roof (" + str(headroom) + " m)" : std::string()) +
            "; use a smaller amplitude (a linear wave is a few mm in a tank this size)");
    s.mode = d.getCheckedOrDefault<int>("mode", 1, [](const int& m) { return m >= 1; },
                                        "mode must be an integer >= 1 (1: one half wavelength across the block)");
    s.x0 = k.min.x;
    s.length = k.max.x - k.min.x;
    return s;
}

Block readBlock(const Entry& e, const TankSpec& t, const Dictionary& tank)
{
    if (!e.isDict()) throw FoamError("Fluid block '" + e.path() + "' must be a dictionary { min (..); max (..); }\n  at " + e.where());
    const Dictionary& b = e.dict();
    Block k{b.get<Vector>("min"), b.get<Vector>("max"), {}};
    auto side = [&](double lo, double hi, const char* axis) {
        if (!(hi > lo))
            throw FoamError("Fluid block '" + e.path() + "' has " + (hi == lo ? "zero size" : "min above max") + " in " +
                            axis + ": max." + axis + " (" + str(hi) + ") must be greater than min." + axis + " (" +
                            str(lo) + ")\n  Fix min and max at " + b.entry("max").where());
    };
    side(k.min.x, k.max.x, "x");
    side(k.min.y, k.max.y, "y");
    if (k.min.x < t.min.x - t.eps || k.min.y < t.min.y - t.eps || k.max.x > t.max.x + t.eps ||
        (t.roof && k.max.y > t.max.y + t.eps))
        throw FoamError("Fluid block '" + e.path() + "' (" + str(k.min.x) + " " + str(k.min.y) + ") - (" + str(k.max.x) +
                        " " + str(k.max.y) + ") extends outside the tank (" + str(t.min.x) + " " + str(t.min.y) +
                        ") - (" + str(t.max.x) + " " + str(t.max.y) + ") of " + tank.name() +
                        "\n  Fix the block's min and max at " + e.where());
    k.eta = readSurfaceElevation(b, k, t);
    return k;
}

const Dictionary& fluidBlocks(const Dictionary& dict)
{
    const Dictionary& blocks = dict.subDict("fluid");
    if (blocks.empty()) throw FoamError("No fluid blocks in " + blocks.name() + "; add one: water { min (..); max (..); }");
    return blocks;
}

// Lattice indices in [lo, hi] (inclusive) whose coordinate lies in [a, b].
double indicesIn(double a, double b, double origin, double l0, double eps, long lo, long hi)
{
    double first = std::max(static_cast<double>(lo), std::ceil((a - eps - origin) / l0));
    double last = std::min(static_cast<double>(hi), std::floor((b + eps - origin) / l0));
    return std::max(0.0, last - first + 1);
}

// Layer k is the rectangle k l0 outside the tank's inner line.
double boundaryCount(const TankSpec& t)
{
    double n = 0;
    for (int k = 0; k < t.wallLayers + t.dummyLayers; ++k) {
        double w = static_cast<double>(t.nx + 2 * k + 1), h = static_cast<double>((t.roof ? t.ny + k : t.ny) + k);
        n += w + 2 * h + (t.roof ? w - 2 : 0);
    }
    return n;
}

} // namespace

BlockEstimate estimateBlockParticles(const Dictionary& dict)
{
    const TankSpec t = readTank(dict, false);
    const Dictionary& tank = dict.subDict("tank");
    BlockEstimate e;
    const double interior = static_cast<double>(t.nx - 1) * static_cast<double>(t.jFluidMax());
    for (const auto& entry : fluidBlocks(dict).entries()) {
        Block b = readBlock(*entry, t, tank);
        e.fluid += indicesIn(b.min.x, b.max.x, t.min.x, t.l0, t.eps, 1, t.nx - 1) *
                   indicesIn(b.min.y, b.max.y + std::abs(b.eta.amplitude), t.min.y, t.l0, t.eps, 1, t.jFluidMax());
    }
    e.fluid = std::min(e.fluid, interior);
    e.boundary = boundaryCount(t);
    // Generation holds each particle twice (a staging list and the fields,
    // both grown by doubling) and one byte per lattice point of the tank.
    e.generatorBytes = 160.0 * e.particles() + static_cast<double>(t.nx + 1) * static_cast<double>(t.ny + 1);
    // positions, U, p and particleType in ascii at 12 digits.
    e.fileBytes = 40.0 * e.particles();
    e.solverBytes = solverBytesPerParticle * e.particles();
    return e;
}

BlockParticles generateBlockParticles(const Dictionary& dict, double rho, double g)
{
    BlockParticles out;
    const TankSpec t = readTank(dict, true);
    const Dictionary& tank = dict.subDict("tank");
    const long nx = t.nx, ny = t.ny;
    const bool roof = t.roof;
    const double l0 = t.l0, eps = t.eps;
    out.l0 = l0;
    Lattice lat{l0, t.min};

    struct P { double x, y, p; int type; double u = 0, v = 0; };
    std::vector<P> fluidP, wallP, dummyP;

    // Fluid: lattice points strictly inside the tank that lie in a block.
    std::vector<char> taken(static_cast<std::size_t>((nx + 1) * (ny + 1)), 0);
    for (const auto& e : fluidBlocks(dict).entries()) {
        const Block blk = readBlock(*e, t, tank);
        std::string init = e->dict().getWordOf("initialPressure", {"hydrostatic", "zero"}, "hydrostatic");
        // A block thrown or carried: its initial velocity (the roof slam, a tank already moving).
        const Vector U = e->dict().getCheckedOrDefault<Vector>(
            "U", Vector{0, 0, 0}, [](const Vector& v) { return std::isfinite(mag(v)); }, "U must be a finite vector (m/s)");
        double top = -1e300;
        // Highest particle of each lattice column: the local surface of a wavy block.
        std::vector<double> columnTop(static_cast<std::size_t>(nx + 1), -1e300);
        std::size_t first = fluidP.size();
        for (long j = 1; j <= t.jFluidMax(); ++j)
            for (long i = 1; i < nx; ++i) {
                double x = lat.x(i), y = lat.y(j);
                if (x < blk.min.x - eps || x > blk.max.x + eps || y < blk.min.y - eps ||
                    y > blk.max.y + blk.eta.at(x) + eps)
                    continue;
                auto& tk = taken[static_cast<std::size_t>(j * (nx + 1) + i)];
                if (tk) continue;  // overlapping blocks: first one wins
                tk = 1;
                fluidP.push_back({x, y, 0.0, fluid, U.x, U.y});
                top = std::max(top, y);
                columnTop[static_cast<std::size_t>(i)] = std::max(columnTop[static_cast<std::size_t>(i)], y);
            }
        if (fluidP.size() == first)
            throw FoamError("Fluid block '" + e->path() + "' contains no lattice point of spacing l0\n  at " + e->where());
        // A flat block keeps one surface (overlapping blocks leave it so); a wavy one
        // is hydrostatic below its own column's top particle.
        auto surfaceAbove = [&](const P& q) {
            return blk.eta.active() ? columnTop[static_cast<std::size_t>(std::lround((q.x - t.min.x) / l0))] : top;
        };
        if (init == "hydrostatic")
            for (std::size_t k = first; k < fluidP.size(); ++k) fluidP[k].p = rho * g * (surfaceAbove(fluidP[k]) - fluidP[k].y);
    }

    // Boundary: layer k is the rectangle k l0 outside the tank's inner line.
    for (int k = 0; k < t.wallLayers + t.dummyLayers; ++k) {
        auto& dst = k < t.wallLayers ? wallP : dummyP;
        int type = k < t.wallLayers ? wall : dummy;
        long i0 = -k, i1 = nx + k, j0 = -k, j1 = roof ? ny + k : ny;
        for (long i = i0; i <= i1; ++i) dst.push_back({lat.x(i), lat.y(j0), 0.0, type});
        for (long j = j0 + 1; j <= j1; ++j) {
            dst.push_back({lat.x(i0), lat.y(j), 0.0, type});
            dst.push_back({lat.x(i1), lat.y(j), 0.0, type});
        }
        if (roof)
            for (long i = i0 + 1; i < i1; ++i) dst.push_back({lat.x(i), lat.y(j1), 0.0, type});
    }

    Particles& parts = out.particles;
    for (const auto* set : {&fluidP, &wallP, &dummyP})
        for (const P& q : *set) {
            parts.x.push_back(q.x);
            parts.y.push_back(q.y);
            parts.u.push_back(q.u);
            parts.v.push_back(q.v);
            parts.p.push_back(q.p);
            parts.type.push_back(q.type);
        }
    parts.countTypes();
    out.domainMin = t.min;
    out.domainMax = t.max;
    if (!roof) out.domainMax.y = t.max.y + (t.max.y - t.min.y);
    return out;
}

} // namespace mps
