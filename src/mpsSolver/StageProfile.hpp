#pragma once
// Wall time per stage of the step, printed at the end of a run so a user
// sees where time goes and that switched-off effects cost nothing.

#include <array>
#include <chrono>
#include <iosfwd>
#include <string>

namespace mps {

enum class Stage { neighbourSearch, motion, viscosity, explicitStep, collision, numberDensity, freeSurface,
                   ppeAssembly, ppeSolve, correction, shifting, output, count };

class StageProfile {
public:
    static const char* name(Stage s);

    class Scope {
    public:
        Scope(StageProfile& p, Stage s) : p_(p), s_(s), t0_(std::chrono::steady_clock::now()) {}
        ~Scope()
        {
            auto i = static_cast<std::size_t>(s_);
            p_.seconds_[i] += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
            ++p_.calls_[i];
        }
    private:
        StageProfile& p_;
        Stage s_;
        std::chrono::steady_clock::time_point t0_;
    };

    Scope time(Stage s) { return Scope(*this, s); }
    double seconds(Stage s) const { return seconds_[static_cast<std::size_t>(s)]; }
    long calls(Stage s) const { return calls_[static_cast<std::size_t>(s)]; }
    // Seconds, share, calls and milliseconds per step of each stage.
    void print(std::ostream& os, long steps) const;

private:
    std::array<double, static_cast<std::size_t>(Stage::count)> seconds_{};
    std::array<long, static_cast<std::size_t>(Stage::count)> calls_{};
};

} // namespace mps
