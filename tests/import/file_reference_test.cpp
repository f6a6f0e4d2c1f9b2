// Names written on Windows read with their backslashes as separators, else as their base
// name beside the model, and nothing outside the model's folder looked at to decide it.
#include "file_reference.h"

#include "test_util.h"

#include <gtest/gtest.h>

namespace vkphong::import {
namespace {

TEST(FileReferences, aPosixNameIsTakenAsWrittenWhetherOrNotItExists) {
    const test::TempDir dir;
    const FileReference r = resolveFileReference(dir.path(), "maps/none.png");
    EXPECT_EQ(r.path, dir.path() / "maps/none.png");
    EXPECT_FALSE(r.warning);
}

TEST(FileReferences, aWindowsNameIsItsBaseNameBesideTheModelUnlessItNamesAFileThere) {
    const test::TempDir dir;
    dir.write("wood.png", "x");
    const FileReference base = resolveFileReference(dir.path(), R"(C:\maps\wood.png)");
    EXPECT_EQ(base.path, dir.path() / "wood.png");
    EXPECT_EQ(base.warning, std::optional<std::string>(R"("C:\maps\wood.png": no such file; using )" +
                                                       (dir.path() / "wood.png").string() +
                                                       " (the name's base name beside the model)"));
    dir.write(R"(odd\name.png)", "x");  // a POSIX file name with a backslash in it is read as it is
    EXPECT_EQ(resolveFileReference(dir.path(), R"(odd\name.png)").path, dir.path() / R"(odd\name.png)");
    EXPECT_EQ(resolveFileReference(dir.path(), R"(C:\maps\none.png)").path, dir.path() / R"(C:\maps\none.png)");
}

// Issue 20 problem 3: assimp's spider.mtl says `map_Kd .\wal67ar_small.jpg`. OBJ and MTL
// names only: a glTF uri is a URI, its backslashes no separators.
TEST(FileReferences, aRelativeWindowsPathHasItsBackslashesReadAsSeparators) {
    const test::TempDir dir;
    std::filesystem::create_directories(dir.path() / "maps");
    dir.write("maps/wood.png", "x");
    dir.write("wal.jpg", "x");
    const FileReference nested = resolveFileReference(dir.path(), R"(maps\wood.png)", true);
    EXPECT_EQ(nested.path, dir.path() / "maps/wood.png");
    EXPECT_FALSE(nested.warning) << "no stand-in: that is the path Windows means";
    const FileReference dot = resolveFileReference(dir.path(), R"(.\wal.jpg)", true);
    EXPECT_EQ(dot.path, dir.path() / "wal.jpg");
    EXPECT_FALSE(dot.warning);
    EXPECT_EQ(resolveFileReference(dir.path(), R"(maps\wood.png)").path, dir.path() / R"(maps\wood.png)")
        << "a glTF uri's: as written";
}

TEST(FileReferences, aWindowsNameOutsideTheFolderIsNotLookedForThere) {
    const test::TempDir dir;
    std::filesystem::create_directories(dir.path() / "model");
    dir.write(R"(up\wood.png)", "outside");  // beside the model's folder, not in it
    dir.write("model/wood.png", "inside");
    const FileReference r = resolveFileReference(dir.path() / "model", R"(../up\wood.png)");
    EXPECT_EQ(r.path, dir.path() / "model" / "wood.png");
    EXPECT_TRUE(r.warning);
}

}  // namespace
}  // namespace vkphong::import
