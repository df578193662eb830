#include "BlockParticles.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>

namespace mps {

namespace {

struct Lattice {
    double l0;
    Vector origin;
    double x(long i) const { return origin.x + static_cast<double>(i) * l0; }
    double y(long j) const { return origin.y + static_cast<double>(j) * l0; }
};

long cellsAlong(double length, double l0, const Dictionary& d, const char* what)
{
    double n = length / l0;
    long r = std::max(2L, std::lround(n));
    // A quick coarse run of a case made for a finer l0 should still start:
    // the tank is rounded to the nearest whole number of l0, and the log says so.
    if (std::abs(n - static_cast<double>(r)) > 1e-6 * n)
        std::cout << "--> Warning: tank " << what << " " << length << " m in " << d.name()
                  << " is not a whole number of l0 = " << l0 << " m; using " << static_cast<double>(r) * l0 << " m ("
                  << r << " l0)\n";
    return r;
}

} // namespace

BlockParticles generateBlockParticles(const Dictionary& dict, double rho, double g)
{
    BlockParticles out;
    const double l0 = dict.getChecked<double>("l0", [](const double& v) { return v > 0; }, "l0 must be > 0");
    out.l0 = l0;
    const Dictionary& tank = dict.subDict("tank");
    Vector tmin = tank.get<Vector>("min"), tmax = tank.get<Vector>("max");
    const bool roof = tank.getOrDefault<bool>("roof", true);
    const int wallLayers = tank.getCheckedOrDefault<int>("wallLayers", 1, [](const int& v) { return v >= 1; }, "wallLayers must be >= 1");
    const int dummyLayers = tank.getCheckedOrDefault<int>("dummyLayers", 2, [](const int& v) { return v >= 0; }, "dummyLayers must be >= 0");
    const long nx = cellsAlong(tmax.x - tmin.x, l0, tank, "width");
    const long ny = cellsAlong(tmax.y - tmin.y, l0, tank, "height");
    tmax.x = tmin.x + static_cast<double>(nx) * l0;
    tmax.y = tmin.y + static_cast<double>(ny) * l0;
    Lattice lat{l0, tmin};
    const double eps = 1e-6 * l0;

    struct P { double x, y, p; int type; };
    std::vector<P> fluidP, wallP, dummyP;

    // Fluid: lattice points strictly inside the tank that lie in a block.
    const Dictionary& blocks = dict.subDict("fluid");
    if (blocks.empty()) throw FoamError("No fluid blocks in " + blocks.name() + "; add one: water { min (..); max (..); }");
    std::vector<char> taken(static_cast<std::size_t>((nx + 1) * (ny + 1)), 0);
    for (const auto& e : blocks.entries()) {
        if (!e->isDict()) throw FoamError("Fluid block '" + e->path() + "' must be a dictionary { min (..); max (..); }\n  at " + e->where());
        const Dictionary& b = e->dict();
        Vector bmin = b.get<Vector>("min"), bmax = b.get<Vector>("max");
        if (bmin.x < tmin.x - eps || bmin.y < tmin.y - eps || bmax.x > tmax.x + eps || (roof && bmax.y > tmax.y + eps))
            throw FoamError("Fluid block '" + e->path() + "' extends outside the tank (" + tank.name() + ")\n  at " + e->where());
        std::string init = b.getWordOf("initialPressure", {"hydrostatic", "zero"}, "hydrostatic");
        double top = -1e300;
        std::size_t first = fluidP.size();
        for (long j = 1; j < ny || (!roof && j <= ny); ++j)
            for (long i = 1; i < nx; ++i) {
                double x = lat.x(i), y = lat.y(j);
                if (x < bmin.x - eps || x > bmax.x + eps || y < bmin.y - eps || y > bmax.y + eps) continue;
                auto& t = taken[static_cast<std::size_t>(j * (nx + 1) + i)];
                if (t) continue;  // overlapping blocks: first one wins
                t = 1;
                fluidP.push_back({x, y, 0.0, fluid});
                top = std::max(top, y);
            }
        if (fluidP.size() == first)
            throw FoamError("Fluid block '" + e->path() + "' contains no lattice point of spacing l0\n  at " + e->where());
        if (init == "hydrostatic")
            for (std::size_t k = first; k < fluidP.size(); ++k) fluidP[k].p = rho * g * (top - fluidP[k].y);
    }

    // Boundary: layer k is the rectangle k l0 outside the tank's inner line.
    for (int k = 0; k < wallLayers + dummyLayers; ++k) {
        auto& dst = k < wallLayers ? wallP : dummyP;
        int type = k < wallLayers ? wall : dummy;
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
            parts.u.push_back(0);
            parts.v.push_back(0);
            parts.p.push_back(q.p);
            parts.type.push_back(q.type);
        }
    parts.countTypes();
    out.domainMin = tmin;
    out.domainMax = tmax;
    if (!roof) out.domainMax.y = tmax.y + (tmax.y - tmin.y);
    return out;
}

} // namespace mps
