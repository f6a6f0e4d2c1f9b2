// The fast OBJ reader against tinyobjloader: on every file it takes, the same data bit
// for bit (so the meshes built from it are the same); every file it leaves to
// tinyobjloader is one tinyobjloader would read otherwise than exactly.
#include "obj/obj_simple_parse.h"

#include "io/input_file.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>
#include <sstream>
#include <initializer_list>
#include <string_view>

namespace vkphong::import {
namespace {

using namespace std::string_view_literals;

ObjData byTinyobj(const std::string& text) {
    std::istringstream stream(text);
    ObjData data;
    std::string errors;
    tinyobj::LoadObj(&data.attrib, &data.shapes, &data.materials, &data.warnings, &errors, &stream, nullptr,
                     /*triangulate=*/false, /*default_vcols_fallback=*/false);
    return data;
}

bool sameBits(const std::vector<tinyobj::real_t>& a, const std::vector<tinyobj::real_t>& b) {
    // memcmp of an empty vector's data() (null) is undefined, and UBSan says so.
    return a.size() == b.size() &&
           (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(tinyobj::real_t)) == 0);
}

// The faces of all shapes, in file order: what the mesh builder reads.
struct Faces {
    std::vector<int> corners;  // vertex, texcoord, normal index of each corner
    std::vector<unsigned> counts;
    std::vector<int> materials;
};

Faces facesOf(const ObjData& data) {
    Faces f;
    for (const tinyobj::shape_t& s : data.shapes) {
        for (const tinyobj::index_t& c : s.mesh.indices) {
            f.corners.insert(f.corners.end(), {c.vertex_index, c.texcoord_index, c.normal_index});
        }
        f.counts.insert(f.counts.end(), s.mesh.num_face_vertices.begin(), s.mesh.num_face_vertices.end());
        f.materials.insert(f.materials.end(), s.mesh.material_ids.begin(), s.mesh.material_ids.end());
    }
    return f;
}

// True when the fast reader took `text`, after checking it read what tinyobjloader does.
bool takenAlike(const std::string& text) {
    ObjData fast;
    if (!parseSimpleObj(text, fast)) return false;
    const ObjData slow = byTinyobj(text);
    EXPECT_TRUE(sameBits(fast.attrib.vertices, slow.attrib.vertices));
    EXPECT_TRUE(sameBits(fast.attrib.normals, slow.attrib.normals));
    EXPECT_TRUE(sameBits(fast.attrib.texcoords, slow.attrib.texcoords));
    EXPECT_TRUE(sameBits(fast.attrib.colors, slow.attrib.colors));
    const Faces a = facesOf(fast), b = facesOf(slow);
    EXPECT_EQ(a.corners, b.corners);
    EXPECT_EQ(a.counts, b.counts);
    EXPECT_EQ(a.materials, b.materials);
    EXPECT_EQ(slow.warnings, "");
    EXPECT_TRUE(slow.materials.empty());
    return true;
}

TEST(SimpleObjParse, readsEveryTestFileItTakesAsTinyobjDoes) {
    int taken = 0;
    for (const char* folder : {VKPHONG_TEST_DATA_DIR "/obj", VKPHONG_FUZZ_SEEDS_DIR "/obj", VKPHONG_ASSETS_DIR}) {
        for (const auto& entry : std::filesystem::recursive_directory_iterator(folder)) {
            if (entry.path().extension() != ".obj") continue;
            SCOPED_TRACE(entry.path().string());
            taken += takenAlike(io::readInputFile(entry.path()));
        }
    }
    EXPECT_GE(taken, 5);  // the subset is what most of these files are
}

TEST(SimpleObjParse, readsFaceForms) {
    EXPECT_TRUE(takenAlike("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\n"
                           "f 1 2 3\nf 1/1 2/2 3/3\nf 1//1 2//1 3//1\nf 1/1/1 2/2/1 3/3/1\nf -3 -2 -1\n"));
    EXPECT_TRUE(takenAlike("\t v\t1 2 3 \r\nv 4 5 6\nv 7 8 9\n# c\n\no a\ng b c\ns 1\nf 1 2 3 \r\n"));
    EXPECT_TRUE(takenAlike("v 1e3 -2.5E-2 0.\nv 1e+2 3 4\nv 5 6 7\nf 1 2 3"));  // no final newline
    EXPECT_TRUE(takenAlike(""));
}

// Each line tinyobjloader reads otherwise than exactly, or warns about or refuses.
TEST(SimpleObjParse, leavesToTinyobjWhatItWouldReadOtherwise) {
    const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvt 0 0\n";
    const std::initializer_list<std::string_view> lines = {
        "v .5 0 0", "v +1 0 0", "v 1 2", "v 1 2 3 0.5 0.5 0.5", "v 1e999 0 0", "v nan 0 0", "v inf 0 0",
        "v 1x 0 0", "vt 0 0 0", "f 1 2", "f 1 2 4", "f 0 1 2", "f -4 1 2", "f 1/ 2 3", "f 1// 2 3",
        "f 1/2 2 3", "f 1//2 2 3", "f +1 2 3", "f 1 2 3\r4", "usemtl red", "mtllib a.mtl", "l 1 2", "p 1",
        "vw 0 0 1", "v 1 2 3\0x"sv};
    for (const std::string_view line : lines) {
        SCOPED_TRACE(std::string(line));
        ObjData data;
        EXPECT_FALSE(parseSimpleObj(tri + std::string(line) + "\n", data));
    }
    std::string big = tri + "f";
    for (int i = 0; i < 256; ++i) big += " 1";
    ObjData data;
    EXPECT_FALSE(parseSimpleObj(big + "\n", data));  // tinyobjloader keeps a face's corner count in a byte
}

// std::from_chars rounds correctly; tinyobjloader sums digits times powers of ten in
// double. Cast to float, the two agree on the numbers OBJ writers print.
TEST(SimpleObjParse, readsNumbersToTheFloatTinyobjReads) {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> value(-1000.0, 1000.0);
    std::uniform_int_distribution<int> digits(0, 9);
    std::string text;
    char buffer[64];
    for (int i = 0; i < 30000; ++i) {
        const char* format = i % 3 == 0 ? "%.*f" : i % 3 == 1 ? "%.*g" : "%.*e";
        std::snprintf(buffer, sizeof buffer, format, digits(random), value(random) / (i % 7 == 0 ? 1e6 : 1.0));
        text += std::string("v ") + buffer + " " + buffer + " 0\n";
    }
    EXPECT_TRUE(takenAlike(text));
}

}  // namespace
}  // namespace vkphong::import
