// Shared by the io tests (input_file, input_record, confine): a fresh folder per test
// and the message a read fails with.
#pragma once

#include "io/input_file.h"

#include <filesystem>
#include <gtest/gtest.h>
#include <string>
#include <unistd.h>

namespace vkphong::io {

class IoFolder : public ::testing::Test {
protected:
    std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                ("vkphong-io-" + std::to_string(::getpid()) + "-" +
                                 ::testing::UnitTest::GetInstance()->current_test_info()->name());
    void SetUp() override { std::filesystem::create_directories(dir); }
    void TearDown() override { std::filesystem::remove_all(dir); }

    // What readInputFile(path) throws; "" if it reads.
    static std::string errorOf(const std::filesystem::path& path) {
        try {
            readInputFile(path);
        } catch (const InputFileError& e) {
            return e.what();
        }
        return "";
    }
};

}  // namespace vkphong::io
