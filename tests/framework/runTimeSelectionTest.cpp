// Run-time selection: a tiny model family defined here, selected by name from
// a dictionary, with its <name>Coeffs sub-dictionary passed to the constructor.

#include "TestSupport.hpp"

#include "runTimeSelection/RunTimeSelection.hpp"

using namespace mps;

namespace {

class Shape {
public:
    using Table = RunTimeSelectionTable<Shape, const Dictionary&, double>;
    virtual ~Shape() = default;
    virtual double area() const = 0;
    virtual std::string coeffsName() const = 0;
};

class Square : public Shape {
public:
    Square(const Dictionary& coeffs, double scale)
        : side_(coeffs.getOrDefault<double>("side", 1.0) * scale), name_(coeffs.name())
    {
    }
    double area() const override { return side_ * side_; }
    std::string coeffsName() const override { return name_; }

private:
    double side_;
    std::string name_;
};

class Rectangle : public Shape {
public:
    Rectangle(const Dictionary& coeffs, double scale)
        : w_(coeffs.get<double>("width") * scale), h_(coeffs.get<double>("height") * scale), name_(coeffs.name())
    {
    }
    double area() const override { return w_ * h_; }
    std::string coeffsName() const override { return name_; }

private:
    double w_, h_;
    std::string name_;
};

} // namespace

// Registered out of alphabetical order: the error must still list them sorted.
MPS_ADD_TO_RUN_TIME_SELECTION_TABLE(Shape, Square, square)
MPS_ADD_TO_RUN_TIME_SELECTION_TABLE(Shape, Rectangle, rectangle)

TEST(RunTimeSelection, ModelsRegisterThemselves)
{
    EXPECT_EQ(Shape::Table::names(), (std::vector<std::string>{"rectangle", "square"}));
    EXPECT_TRUE(Shape::Table::found("square"));
    EXPECT_FALSE(Shape::Table::found("circle"));
}

TEST(RunTimeSelection, CoeffsReachTheConstructor)
{
    Dictionary d = Dictionary::readString("shape rectangle;\nrectangleCoeffs { width 2; height 3; }\n"
                                          "squareCoeffs { side 100; }\n",
                                          "constant/shapeProperties");
    auto s = selectModel<Shape>(d, "shape", "", 2.0);
    ASSERT_TRUE(s);
    EXPECT_DOUBLE_EQ(s->area(), 24.0);  // (2*2) * (3*2): coeffs and the extra argument both arrive
    EXPECT_EQ(s->coeffsName(), "constant/shapeProperties.rectangleCoeffs");
}

TEST(RunTimeSelection, MissingCoeffsGiveAnEmptyDictionaryNamedAsIfPresent)
{
    Dictionary d = Dictionary::readString("shape square;\n", "constant/shapeProperties");
    auto s = selectModel<Shape>(d, "shape", "", 3.0);
    EXPECT_DOUBLE_EQ(s->area(), 9.0);
    EXPECT_EQ(s->coeffsName(), "constant/shapeProperties.squareCoeffs");
    // A model that needs a coefficient says which one, in which dictionary.
    Dictionary r = Dictionary::readString("shape rectangle;\nrectangleCoeffs { width 2; }\n", "constant/shapeProperties");
    EXPECT_FOAM_ERROR((selectModel<Shape>(r, "shape", "", 1.0)), "Keyword 'height' is undefined",
                      "constant/shapeProperties.rectangleCoeffs");
}

TEST(RunTimeSelection, DefaultModelWhenKeywordAbsent)
{
    Dictionary d = Dictionary::readString("squareCoeffs { side 4; }\n", "constant/shapeProperties");
    EXPECT_DOUBLE_EQ(selectModel<Shape>(d, "shape", "square", 1.0)->area(), 16.0);
    // Without a default the keyword is required.
    EXPECT_FOAM_ERROR((selectModel<Shape>(d, "shape", "", 1.0)), "Keyword 'shape' is undefined",
                      "constant/shapeProperties");
}

TEST(RunTimeSelection, UnknownNameListsValidNamesSorted)
{
    Dictionary d = Dictionary::readString("a 1;\nshape  triangle;\n", "constant/shapeProperties");
    std::string msg = mpsTest::errorOf([&] { selectModel<Shape>(d, "shape", "", 1.0); });
    EXPECT_TRUE(mpsTest::containsAll(msg, {"Unknown shape type 'triangle'", "constant/shapeProperties:2:1",
                                           "Valid shape types are:\n2\n(\n    rectangle\n    square\n)"}));
    // An unknown default names where it came from.
    Dictionary e = Dictionary::readString("", "constant/shapeProperties");
    EXPECT_FOAM_ERROR((selectModel<Shape>(e, "shape", "hexagon", 1.0)), "Unknown shape type 'hexagon'",
                      "default of constant/shapeProperties.shape");
}
