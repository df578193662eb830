#include "VtkWriter.hpp"
#include "caseIO/TimeFolders.hpp"
#include "dictionary/FoamError.hpp"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkIndent.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUtilities.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace fs = std::filesystem;

namespace mps {

namespace {

vtkSmartPointer<vtkDoubleArray> doubleArray(const char* name, std::size_t n, int components = 1)
{
    auto a = vtkSmartPointer<vtkDoubleArray>::New();
    a->SetName(name);
    a->SetNumberOfComponents(components);
    a->SetNumberOfTuples(static_cast<vtkIdType>(n));
    a->Fill(0.0);
    return a;
}

vtkSmartPointer<vtkIntArray> intArray(const char* name, std::size_t n)
{
    auto a = vtkSmartPointer<vtkIntArray>::New();
    a->SetName(name);
    a->SetNumberOfTuples(static_cast<vtkIdType>(n));
    a->Fill(0);
    return a;
}

// One point array by name; the fields of the unknown rows read 0 on dummies.
vtkSmartPointer<vtkDataArray> pointArray(const std::string& name, const ParticleSnapshot& s)
{
    const Particles& P = s.particles;
    const std::size_t n = P.size();
    if (name == "p" || name == "nByN0" || name == "surfaceVector") {
        auto a = doubleArray(name.c_str(), n);
        double* d = a->GetPointer(0);
        if (name == "p") std::copy(P.p.begin(), P.p.end(), d);
        if (name == "nByN0")
            for (std::size_t i = 0; i < std::min(n, s.n.size()); ++i) d[i] = s.n[i] / s.n0;
        if (name == "surfaceVector") std::copy_n(s.surfaceVector.begin(), std::min(n, s.surfaceVector.size()), d);
        return a;
    }
    if (name == "U") {
        auto a = doubleArray("U", n, 3);
        double* d = a->GetPointer(0);
        for (std::size_t i = 0; i < n; ++i) {
            d[3 * i] = P.u[i];
            d[3 * i + 1] = P.v[i];
        }
        return a;
    }
    auto a = intArray(name.c_str(), n);
    int* d = a->GetPointer(0);
    if (name == "particleType") std::copy(P.type.begin(), P.type.end(), d);
    if (name == "freeSurface") std::copy_n(s.surface.begin(), std::min(n, s.surface.size()), d);
    if (name == "id")
        for (std::size_t i = 0; i < n; ++i) d[i] = P.idOf(i);
    return a;
}

vtkSmartPointer<vtkPolyData> polyData(const ParticleSnapshot& s, const std::vector<std::string>& fields)
{
    const Particles& P = s.particles;
    const auto n = static_cast<vtkIdType>(P.size());
    auto xyz = doubleArray("Points", P.size(), 3);
    auto ids = vtkSmartPointer<vtkIdTypeArray>::New();
    ids->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i) {
        xyz->SetTuple3(i, P.x[static_cast<std::size_t>(i)], P.y[static_cast<std::size_t>(i)], 0.0);
        ids->SetValue(i, i);
    }
    vtkNew<vtkPoints> points;
    points->SetData(xyz);
    vtkNew<vtkCellArray> verts;
    verts->SetData(1, ids);
    auto pd = vtkSmartPointer<vtkPolyData>::New();
    pd->SetPoints(points);
    pd->SetVerts(verts);
    for (const auto& f : fields) pd->GetPointData()->AddArray(pointArray(f, s));
    // TimeValue lets ParaView place a single file, or a plain file series, in time.
    auto time = doubleArray("TimeValue", 1);
    time->SetValue(0, s.time);
    pd->GetFieldData()->AddArray(time);
    return pd;
}

std::string exact(double v)
{
    std::ostringstream os;
    os << std::setprecision(17) << v;
    return os.str();
}

bool sameTime(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max({1.0, std::abs(a), std::abs(b)}); }

} // namespace

const std::vector<std::string>& vtkFieldNames()
{
    static const std::vector<std::string> names{"p", "U", "nByN0", "particleType", "freeSurface", "surfaceVector", "id"};
    return names;
}

void writeVtkParticles(const std::string& file, const ParticleSnapshot& s, const VtkOptions& options)
{
    fs::path target(file);
    fs::create_directories(target.parent_path());
    fs::path tmp = target.parent_path() / ("." + target.filename().string() + ".tmp");
    vtkNew<vtkXMLPolyDataWriter> w;
    w->SetInputData(polyData(s, options.fields));
    w->SetFileName(tmp.string().c_str());
    w->SetHeaderTypeToUInt64();
    if (options.binary) {
        w->SetDataModeToAppended();
        w->EncodeAppendedDataOff();
        w->SetCompressorTypeToNone();
        if (options.compress) {
            w->SetCompressorTypeToZLib();
            // Level 1 halves the write time of the default for 1 % more bytes.
            w->SetCompressionLevel(1);
        }
    } else {
        w->SetDataModeToAscii();
        w->SetCompressorTypeToNone();
    }
    if (!w->Write() || w->GetErrorCode() != 0) {
        std::error_code ec;
        fs::remove(tmp, ec);
        throw FoamError("vtkXMLPolyDataWriter could not write " + file);
    }
    fs::rename(tmp, target);
}

PvdCollection::PvdCollection(std::string path) : path_(std::move(path))
{
    if (!fs::exists(path_)) return;
    vtkSmartPointer<vtkXMLDataElement> root;
    root.TakeReference(vtkXMLUtilities::ReadElementFromFile(path_.c_str()));
    vtkXMLDataElement* c = root ? root->FindNestedElementWithName("Collection") : nullptr;
    if (!c) {
        std::cout << "--> FOAM Warning: " << path_ << " is not a ParaView collection; starting a new one\n";
        return;
    }
    for (int i = 0; i < c->GetNumberOfNestedElements(); ++i) {
        vtkXMLDataElement* e = c->GetNestedElement(i);
        const char* t = e->GetAttribute("timestep");
        const char* f = e->GetAttribute("file");
        // An entry whose file is gone (deleted by hand) would stop ParaView loading the series.
        if (t && f && fs::exists(fs::path(path_).parent_path() / f)) add(std::strtod(t, nullptr), f);
    }
}

const PvdCollection::DataSet* PvdCollection::find(double t) const
{
    for (const auto& s : sets_)
        if (sameTime(s.time, t)) return &s;
    return nullptr;
}

void PvdCollection::keepBefore(double t)
{
    sets_.erase(std::remove_if(sets_.begin(), sets_.end(),
                               [&](const DataSet& s) { return s.time > t || sameTime(s.time, t); }),
                sets_.end());
}

void PvdCollection::add(double t, const std::string& file)
{
    sets_.erase(std::remove_if(sets_.begin(), sets_.end(), [&](const DataSet& s) { return sameTime(s.time, t); }),
                sets_.end());
    auto at = std::upper_bound(sets_.begin(), sets_.end(), t, [](double v, const DataSet& s) { return v < s.time; });
    sets_.insert(at, {t, file});
}

void PvdCollection::write() const
{
    vtkNew<vtkXMLDataElement> root;
    root->SetName("VTKFile");
    root->SetAttribute("type", "Collection");
    root->SetAttribute("version", "0.1");
    root->SetAttribute("byte_order", "LittleEndian");
    vtkNew<vtkXMLDataElement> collection;
    collection->SetName("Collection");
    for (const auto& s : sets_) {
        vtkNew<vtkXMLDataElement> e;
        e->SetName("DataSet");
        e->SetAttribute("timestep", exact(s.time).c_str());
        e->SetAttribute("group", "");
        e->SetAttribute("part", "0");
        e->SetAttribute("file", s.file.c_str());
        collection->AddNestedElement(e);
    }
    root->AddNestedElement(collection);
    std::ostringstream os;
    os << "<?xml version=\"1.0\"?>\n";
    root->PrintXML(os, vtkIndent());
    writeFileAtomically(path_, os.str());
}

} // namespace mps
