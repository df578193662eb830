// Measured motion from a table: columns time, x, y, angle (degrees) in a text
// file (`file`, relative to the case), linearly interpolated; the velocity is
// the slope of the interval. Lines starting with '#' are comments.

#include "MotionModel.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace mps {

class TabulatedMotion : public MotionModel {
public:
    TabulatedMotion(const Dictionary& coeffs, const std::string& caseDir)
    {
        origin_ = coeffs.getOrDefault<Vector>("origin", Vector{});
        file_ = coeffs.get<std::string>("file");
        std::filesystem::path p = file_;
        if (p.is_relative()) p = std::filesystem::path(caseDir) / p;
        std::ifstream in(p);
        if (!in) coeffs.failValue("file", "cannot open motion table " + p.string());
        std::string line;
        int lineNo = 0;
        while (std::getline(in, line)) {
            ++lineNo;
            auto h = line.find_first_not_of(" \t");
            if (h == std::string::npos || line[h] == '#') continue;
            std::istringstream is(line);
            Row r;
            if (!(is >> r.t >> r.x >> r.y >> r.deg))
                throw FoamError("Motion table " + p.string() + ":" + std::to_string(lineNo) +
                                ": expected four numbers (time x y angle), got '" + line + "'");
            if (!rows_.empty() && r.t <= rows_.back().t)
                throw FoamError("Motion table " + p.string() + ":" + std::to_string(lineNo) +
                                ": times must increase");
            rows_.push_back(r);
        }
        if (rows_.size() < 2) throw FoamError("Motion table " + p.string() + " needs at least two rows");
    }
    RigidMotion at(double t) const override
    {
        if (t < rows_.front().t - 1e-12 || t > rows_.back().t + 1e-12)
            throw FoamError("Tabulated motion: time " + std::to_string(t) + " is outside the table " + file_ + " (" +
                            std::to_string(rows_.front().t) + " to " + std::to_string(rows_.back().t) +
                            "); extend the table or reduce endTime");
        auto it = std::upper_bound(rows_.begin(), rows_.end(), t, [](double v, const Row& r) { return v < r.t; });
        std::size_t k = std::min<std::size_t>(std::max<std::ptrdiff_t>(it - rows_.begin(), 1), rows_.size() - 1);
        const Row& a = rows_[k - 1];
        const Row& b = rows_[k];
        double dt = b.t - a.t, w = (t - a.t) / dt;
        const double d2r = M_PI / 180.0;
        RigidMotion m;
        m.X = a.x + w * (b.x - a.x);
        m.Y = a.y + w * (b.y - a.y);
        m.theta = d2r * (a.deg + w * (b.deg - a.deg));
        m.U = (b.x - a.x) / dt;
        m.V = (b.y - a.y) / dt;
        m.omega = d2r * (b.deg - a.deg) / dt;
        return m;
    }
    std::string describe() const override { return "tabulatedMotion, " + std::to_string(rows_.size()) + " rows from " + file_; }

private:
    struct Row { double t, x, y, deg; };
    std::vector<Row> rows_;
    std::string file_;
};

MPS_ADD_TO_RUN_TIME_SELECTION_TABLE(MotionModel, TabulatedMotion, tabulatedMotion)

} // namespace mps
