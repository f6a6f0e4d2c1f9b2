// Shared by the unit tests: closed-form matrices written out by hand (in double, so
// they are independent of the float code under test), element-wise comparisons,
// a temporary folder for files the loader reads and a check of refused file kinds.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <glm/glm.hpp>
#include <numbers>
#include <random>
#include <string>
#include <sys/stat.h>

namespace vkphong::test {

inline double rad(double degrees) { return degrees * std::numbers::pi / 180.0; }

// A matrix given row by row, as printed in textbooks (glm stores columns).
inline glm::dmat4 rows(double a00, double a01, double a02, double a03,  //
                       double a10, double a11, double a12, double a13,  //
                       double a20, double a21, double a22, double a23,  //
                       double a30, double a31, double a32, double a33) {
    return glm::transpose(glm::dmat4(a00, a01, a02, a03, a10, a11, a12, a13, a20, a21, a22, a23, a30, a31, a32, a33));
}

inline glm::dmat4 Rx(double degrees) {
    const double c = std::cos(rad(degrees)), s = std::sin(rad(degrees));
    return rows(1, 0, 0, 0,  //
                0, c, -s, 0,  //
                0, s, c, 0,  //
                0, 0, 0, 1);
}

inline glm::dmat4 Ry(double degrees) {
    const double c = std::cos(rad(degrees)), s = std::sin(rad(degrees));
    return rows(c, 0, s, 0,  //
                0, 1, 0, 0,  //
                -s, 0, c, 0,  //
                0, 0, 0, 1);
}

inline glm::dmat4 Rz(double degrees) {
    const double c = std::cos(rad(degrees)), s = std::sin(rad(degrees));
    return rows(c, -s, 0, 0,  //
                s, c, 0, 0,  //
                0, 0, 1, 0,  //
                0, 0, 0, 1);
}

inline glm::dmat4 T(double x, double y, double z) {
    return rows(1, 0, 0, x,  //
                0, 1, 0, y,  //
                0, 0, 1, z,  //
                0, 0, 0, 1);
}

inline glm::dmat4 S(double x, double y, double z) {
    return rows(x, 0, 0, 0,  //
                0, y, 0, 0,  //
                0, 0, z, 0,  //
                0, 0, 0, 1);
}

template <int C, int R, typename A, typename B>
void expectNear(const glm::mat<C, R, A>& actual, const glm::mat<C, R, B>& expected, double tolerance) {
    for (int c = 0; c < C; ++c) {
        for (int r = 0; r < R; ++r) {
            EXPECT_NEAR(actual[c][r], expected[c][r], tolerance) << "row " << r << ", column " << c;
        }
    }
}

template <int N, typename A, typename B>
void expectNear(const glm::vec<N, A>& actual, const glm::vec<N, B>& expected, double tolerance) {
    for (int i = 0; i < N; ++i) EXPECT_NEAR(actual[i], expected[i], tolerance) << "component " << i;
}

// A fresh folder under the system temp dir, removed with everything in it.
class TempDir {
public:
    TempDir() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        const std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "test";
        path_ = std::filesystem::temp_directory_path() /
                ("vkphong_unit_" + name + "_" + std::to_string(std::random_device{}()));
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~TempDir() {
        std::error_code ignored;
        std::filesystem::remove_all(path_, ignored);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    const std::filesystem::path& path() const { return path_; }

    std::filesystem::path write(const std::string& name, const std::string& text) const {
        const std::filesystem::path file = path_ / name;
        std::filesystem::create_directories(file.parent_path());
        std::ofstream(file, std::ios::binary) << text;
        return file;
    }

private:
    std::filesystem::path path_;
};

// Expects `errorOf(path)`, the message loading `path` gives, to refuse a character
// device, a FIFO (named `fifoName`, which nothing writes: reading it would block) and a
// folder by kind, as io::readInputFile words it.
template <typename ErrorOf>
void expectOnlyRegularFilesRead(const std::string& fifoName, ErrorOf errorOf) {
    const TempDir dir;
    EXPECT_EQ(errorOf("/dev/zero"), "/dev/zero: not a regular file (a character device)");
    const std::filesystem::path fifo = dir.path() / fifoName;
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    EXPECT_EQ(errorOf(fifo), fifo.string() + ": not a regular file (a FIFO)");
    EXPECT_EQ(errorOf(dir.path()), dir.path().string() + ": not a regular file (a folder)");
}

}  // namespace vkphong::test
