#pragma once
// ParaView output: the particles of one time as a VTK XML PolyData file
// (.vtp, one vertex cell per particle), written by the VTK library, and the
// ParaView collection (.pvd) that makes the files one animated time series.
// Files are replaced atomically, so ParaView can open a running case and a
// killed run never leaves half a file behind.

#include "particles/Particles.hpp"

#include <string>
#include <vector>

namespace mps {

// The state of one write time. Per-particle arrays of `particles` cover every
// particle; `surface`, `n` and `surfaceVector` cover the leading unknown rows
// (fluid and wall) and read 0 for the dummies, as in the time folders.
struct ParticleSnapshot {
    const Particles& particles;
    const std::vector<char>& surface;
    const std::vector<double>& n;              // n* at the number-density radius
    double n0;
    const std::vector<double>& surfaceVector;  // |F| of the surface-vector model
    double time;
};

struct VtkOptions {
    std::vector<std::string> fields;  // point arrays to write (vtkFieldNames())
    bool binary = true;               // raw appended data; false: ascii
    bool compress = true;             // zlib, binary only
};

// Point arrays the writer can produce, in the order they are written.
const std::vector<std::string>& vtkFieldNames();

// Writes the snapshot to `file` (temporary file + rename). Throws FoamError.
void writeVtkParticles(const std::string& file, const ParticleSnapshot& s, const VtkOptions& options);

// A ParaView .pvd collection: one DataSet per time, sorted by time.
class PvdCollection {
public:
    struct DataSet {
        double time;
        std::string file;  // relative to the .pvd's folder
    };

    // Reads `path` when it exists; a damaged file is reported and dropped, and
    // so are entries whose file is missing.
    explicit PvdCollection(std::string path);

    const std::vector<DataSet>& dataSets() const { return sets_; }
    // The entry at time t (to round-off), or null.
    const DataSet* find(double t) const;
    // Keeps only the entries before t: a restart continues the series from there.
    void keepBefore(double t);
    // Adds the file of time t, replacing an entry at the same time.
    void add(double t, const std::string& file);
    // Writes the collection atomically.
    void write() const;

private:
    std::string path_;
    std::vector<DataSet> sets_;
};

} // namespace mps
