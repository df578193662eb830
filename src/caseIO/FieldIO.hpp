#pragma once
// Particle fields in OpenFOAM's field-file format: FoamFile header followed by
// "N ( ... )" (ascii) or "N(<raw bytes>)" (binary), as OpenFOAM's
// scalarField / vectorField / labelField files of a lagrangian cloud.

#include "../dictionary/Primitives.hpp"

#include <string>
#include <vector>

namespace mps {

enum class WriteFormat { ascii, binary };

struct FieldHeader {
    std::string className;  // scalarField, vectorField, labelField
    std::string object;
    std::string location;
    WriteFormat format = WriteFormat::ascii;
};

std::string foamFileHeader(const FieldHeader& h);

void writeScalarField(const std::string& path, const FieldHeader& h, const std::vector<double>& v, int precision);
void writeVectorField(const std::string& path, const FieldHeader& h, const std::vector<double>& x,
                      const std::vector<double>& y, int precision);
void writeLabelField(const std::string& path, const FieldHeader& h, const std::vector<int>& v);

// Readers check the class and the list length; errors name the file.
std::vector<double> readScalarField(const std::string& path);
void readVectorField(const std::string& path, std::vector<double>& x, std::vector<double>& y);
std::vector<int> readLabelField(const std::string& path);

// The same readers on text already in memory; name is what errors call it.
std::vector<double> parseScalarField(const std::string& name, const std::string& text);
void parseVectorField(const std::string& name, const std::string& text, std::vector<double>& x,
                      std::vector<double>& y);
std::vector<int> parseLabelField(const std::string& name, const std::string& text);

// The list size of a field file (className: scalarField, vectorField or
// labelField), from its head only: cheap on a large file. A size larger than
// the file can hold is an error, before anything is allocated for it.
long readFieldSize(const std::string& path, const std::string& className);

} // namespace mps
