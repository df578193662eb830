#pragma once
// Small helpers shared by the framework tests: scratch folders, file I/O and
// assertions on error messages.

#include "dictionary/FoamError.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <sstream>
#include <string>
#include <vector>

namespace mpsTest {

namespace fs = std::filesystem;

// A fresh folder under the system temporary directory, removed on destruction.
class TempDir {
public:
    TempDir()
    {
        std::string tmpl = (fs::temp_directory_path() / "mpsFrameworkTest.XXXXXX").string();
        std::vector<char> buf(tmpl.begin(), tmpl.end());
        buf.push_back('\0');
        if (!mkdtemp(buf.data())) throw std::runtime_error("mkdtemp failed for " + tmpl);
        path_ = buf.data();
    }
    ~TempDir()
    {
        std::error_code ec;
        fs::remove_all(path_, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    const fs::path& path() const { return path_; }
    std::string str() const { return path_.string(); }
    std::string operator/(const std::string& rel) const { return (path_ / rel).string(); }

private:
    fs::path path_;
};

inline void writeFile(const std::string& path, const std::string& text)
{
    fs::path p(path);
    if (p.has_parent_path()) fs::create_directories(p.parent_path());
    std::ofstream os(path, std::ios::binary);
    os << text;
    if (!os) throw std::runtime_error("cannot write " + path);
}

inline std::string readFile(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read " + path);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// The message of the mps::FoamError thrown by fn, or "" (and a test failure)
// when fn does not throw one.
inline std::string errorOf(const std::function<void()>& fn)
{
    try {
        fn();
    } catch (const mps::FoamError& e) {
        return e.what();
    } catch (const std::exception& e) {
        ADD_FAILURE() << "expected mps::FoamError, got another exception: " << e.what();
        return e.what();
    }
    ADD_FAILURE() << "expected an mps::FoamError, but nothing was thrown";
    return "";
}

inline ::testing::AssertionResult containsAll(const std::string& text, std::initializer_list<std::string> parts)
{
    for (const auto& p : parts)
        if (text.find(p) == std::string::npos)
            return ::testing::AssertionFailure() << "'" << p << "' not found in:\n" << text;
    return ::testing::AssertionSuccess();
}

} // namespace mpsTest

// Expects `stmt` to throw an mps::FoamError whose message contains every string given.
#define EXPECT_FOAM_ERROR(stmt, ...) \
    EXPECT_TRUE(::mpsTest::containsAll(::mpsTest::errorOf([&]() { stmt; }), {__VA_ARGS__}))
