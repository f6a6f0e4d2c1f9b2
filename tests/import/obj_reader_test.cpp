// vkphong's own OBJ and MTL readers (obj_reader.h, obj_mtl.h): what they read from
// each line form, names with spaces, lines and points as their own runs, faces past
// tinyobjloader's 255 corners, text encodings, and refusals at FILE:LINE in vkphong's
// words (issue 20, problems 4, 5, 6 and 9).
#include "obj/obj_mtl.h"
#include "obj/obj_reader.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace vkphong::import {
namespace {

const std::filesystem::path kFile = "m.obj";
const std::string kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

std::string refusal(const std::string& text) {
    try {
        (void)readObj(text, kFile);
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(ObjReader, readsCornerFormsAndIndicesBothWays) {
    const ObjData d = readObj(kTriangle + "vt 0 0\nvt 1 0 0.5\nvn 0 0 1\n"
                                          "f 1 2 3\nf 1/1 2/2 3/1\nf 1//1 2//1 3//1\nf 1/1/1 2/2/1 3/1/1\nf -3 -2 -1\n"
                                          "f 1/ 2// 3\n",
                              kFile);
    ASSERT_EQ(d.counts, (std::vector<std::uint32_t>(6, 3)));
    EXPECT_EQ(d.texcoords, (std::vector<float>{0, 0, 1, 0}));  // w is read and left out
    const auto corner = [&](std::size_t face, std::size_t k) { return d.corners.at(3 * face + k); };
    EXPECT_EQ(corner(1, 1).vt, 1);
    EXPECT_EQ(corner(1, 1).vn, -1);
    EXPECT_EQ(corner(2, 2).vt, -1);
    EXPECT_EQ(corner(2, 2).vn, 0);
    EXPECT_EQ(corner(4, 0).v, 0);  // -3: three back from the last v above
    EXPECT_EQ(corner(5, 1).vt, -1);
    ASSERT_EQ(d.runs.size(), 1u);
    EXPECT_EQ(d.runs[0].material, -1);
}

TEST(ObjReader, aPositiveIndexMayNameAVertexFurtherDown) {
    const ObjData d = readObj("f 1 2 3\n" + kTriangle, kFile);
    EXPECT_EQ(d.corners.at(2).v, 2);
}

TEST(ObjReader, vertexColoursAreKeptOnlyWhenEveryVertexHasOne) {
    EXPECT_EQ(readObj("v 0 0 0 1 0 0\nv 1 0 0 0 1 0\n", kFile).colors, (std::vector<float>{1, 0, 0, 0, 1, 0}));
    EXPECT_TRUE(readObj("v 0 0 0 1 0 0\nv 1 0 0\n", kFile).colors.empty());
    const ObjData w = readObj("v 1 2 3 0.5\n", kFile);  // x y z w: w is a curve weight, not a colour
    EXPECT_EQ(w.positions, (std::vector<float>{1, 2, 3}));
    EXPECT_TRUE(w.colors.empty());
}

// Problem 4: a name is the rest of its line (trailing blanks trimmed), not its first word.
TEST(ObjReader, usemtlAndMtllibNamesKeepTheirSpaces) {
    const ObjData d = readObj("mtllib my looks.mtl\n" + kTriangle +
                                  "usemtl  Hard Shiny Plastic White \nf 1 2 3\nusemtl red\nf 1 2 3\n"
                                  "usemtl Hard Shiny Plastic White\nf 1 2 3\nusemtl\nf 1 2 3\n",
                              kFile);
    EXPECT_EQ(d.materials, (std::vector<std::string>{"Hard Shiny Plastic White", "red", ""}));
    ASSERT_EQ(d.runs.size(), 4u);
    EXPECT_EQ(d.runs[2].material, 0);
    EXPECT_EQ(d.runs[3].material, 2) << "a usemtl without a name names the newmtl without one";
    ASSERT_EQ(d.libraries.size(), 1u);
    EXPECT_EQ(d.libraries[0].text, "my looks.mtl");
    EXPECT_EQ(d.libraries[0].line, 1u);
}

// Problem 6: l and p lines are elements of their own primitive, in runs split by
// primitive and material as faces are by material.
TEST(ObjReader, linesAndPointsAreRunsOfTheirPrimitive) {
    const ObjData d = readObj(kTriangle + "vt 0 0\nl 1 2 3\nl 1/1 2/1\np 1 2 3\nf 1 2 3\np 3\nl 2\n", kFile);
    EXPECT_EQ(d.counts, (std::vector<std::uint32_t>{3, 2, 3, 3, 1}));
    ASSERT_EQ(d.runs.size(), 4u);
    EXPECT_EQ(d.runs[0].primitive, scene::Primitive::Lines);
    EXPECT_EQ(d.runs[1].primitive, scene::Primitive::Points);
    EXPECT_EQ(d.runs[1].firstElement, 2u);
    EXPECT_EQ(d.runs[2].primitive, scene::Primitive::Triangles);
    EXPECT_EQ(d.runs[3].primitive, scene::Primitive::Points);
    EXPECT_EQ(d.shortLines, 1u) << "l 2: one point is no line";
}

// Problem 5: tinyobjloader kept a face's corner count in a byte.
TEST(ObjReader, facesOfThousandsOfCornersAreReadAndPastTheLimitRefusedAtTheirLine) {
    std::string face = "f";
    for (std::size_t k = 0; k < kMaxFaceCorners; ++k) face.append(" ").append(std::to_string(k % 3 + 1));
    EXPECT_EQ(readObj(kTriangle + face + "\n", kFile).counts, std::vector<std::uint32_t>{kMaxFaceCorners});
    EXPECT_EQ(refusal(kTriangle + "\n" + face + " 1\n"),
              "m.obj:5: a face of more than 4096 corners (at most 4096 are supported)");
}

TEST(ObjReader, shortFacesAreCountedAndNotKept) {
    const ObjData d = readObj(kTriangle + "f\nf 1 2\nf 1 2 3\n", kFile);
    EXPECT_EQ(d.shortFaces, 2u);
    EXPECT_EQ(d.counts, std::vector<std::uint32_t>{3});
    EXPECT_EQ(d.corners.size(), 3u);
}

// Problem 9: read byte by byte, UTF-16 is text with a NUL between letters.
TEST(ObjReader, utf16TextIsRefusedByNameAndAUtf8ByteOrderMarkSkipped) {
    std::string be = "\xFE\xFF", le = "\xFF\xFE", bare;
    for (const char c : kTriangle + "f 1 2 3\n") {
        be += std::string{'\0', c};
        le += std::string{c, '\0'};
        bare += std::string{'\0', c};
    }
    const std::string tail = " text; OBJ files are read as UTF-8 or ASCII";
    EXPECT_EQ(refusal(be), "m.obj: the file is UTF-16 (big-endian)" + tail);
    EXPECT_EQ(refusal(le), "m.obj: the file is UTF-16 (little-endian)" + tail);
    EXPECT_EQ(refusal(bare), "m.obj: the file is UTF-16 (big-endian)" + tail) << "no byte order mark";
    EXPECT_EQ(readObj("\xEF\xBB\xBF" + kTriangle + "f 1 2 3\n", kFile).counts.size(), 1u);
}

TEST(ObjReader, oldMacLineEndsAndCommentsAfterValues) {
    const ObjData d = readObj("v 0 0 0\rv 1 0 0 # x\rv 0 1 0\rf 1 2 3 # a face\r", kFile);
    EXPECT_EQ(d.positions.size(), 9u);
    EXPECT_EQ(d.counts, std::vector<std::uint32_t>{3});
}

// Problem 9: every refusal names its line in vkphong's words.
TEST(ObjReader, refusalsNameTheLineInWords) {
    EXPECT_EQ(refusal(kTriangle + "f 1 2 0\n"), "m.obj:4: vertex index \"0\": OBJ indices start at 1 (negative ones count back)");
    EXPECT_EQ(refusal(kTriangle + "vn 0 0 1\nf 1 2 1//1/4\n"), "m.obj:5: corner \"1//1/4\" has more than three parts");
    EXPECT_EQ(refusal("v 1 2\n"), "m.obj:1: a v line needs x y z, got 2 values");
    EXPECT_EQ(refusal("vn 1 2\n"), "m.obj:1: a vn line needs 3 values, got 2");
    EXPECT_EQ(refusal("v 1 2 3.1+e2\n"), "m.obj:1: \"3.1+e2\" is not a number");
    EXPECT_EQ(refusal(kTriangle + "f 1 2 -4\n"), "m.obj:4: vertex index \"-4\" out of range (3 vertices above the line)");
    EXPECT_EQ(refusal(kTriangle + "l 1 9\n"), "m.obj:4: vertex index \"9\" out of range (3 vertices in the file)");
}

TEST(MtlReader, readsColoursNamesWithSpacesAndMapOptions) {
    const std::vector<MtlMaterial> m = readMtl(
        "Kd 1 1 1\nnewmtl Hard Shiny Plastic White \nKa 0.5\nKd 0.1 0.2 0.3\nKs 2 0 0\nNs 5000\n"
        "newmtl textured\nmap_Kd -clamp on -o 0.5 0.25 -s 2 4 my wood.png \nnewmtl spectral\nKd spectral x.rfl\n",
        "m.mtl");
    ASSERT_EQ(m.size(), 3u);
    EXPECT_EQ(m[0].phong.name, "Hard Shiny Plastic White");
    EXPECT_EQ(m[0].phong.ka, glm::vec3(0.5f)) << "one value is grey";
    EXPECT_EQ(m[0].phong.kd, glm::vec3(0.1f, 0.2f, 0.3f));
    EXPECT_EQ(m[0].phong.ks, glm::vec3(1, 0, 0));
    EXPECT_EQ(m[0].phong.shininess, 1000.0f);
    EXPECT_EQ(m[1].mapKd, "my wood.png");
    EXPECT_TRUE(m[1].clamp);
    EXPECT_EQ(m[1].mapLine, 8u);
    EXPECT_EQ(m[1].phong.kd, glm::vec3(0.6f)) << "map_Kd without Kd";
    // OBJ's (u, v) -> (2u + 0.5, 4v + 0.25), in vkphong's flipped v: v' = 4v + (1 - 4 - 0.25).
    const glm::vec3 corner = m[1].uvTransform * glm::vec3(0, 1, 1);  // OBJ (0, 0)
    EXPECT_FLOAT_EQ(corner.x, 0.5f);
    EXPECT_FLOAT_EQ(corner.y, 1.0f - 0.25f);
    EXPECT_EQ(m[2].phong.kd, glm::vec3(0.0f)) << "the spectral form is skipped";
}

TEST(MtlReader, aValueThatIsNotANumberIsRefusedAtItsLine) {
    EXPECT_THROW((void)readMtl("newmtl a\nKd 1 x 1\n", "m.mtl"), std::runtime_error);
    try {
        (void)readMtl("newmtl a\nKd 1 x 1\n", "m.mtl");
    } catch (const std::runtime_error& e) {
        EXPECT_STREQ(e.what(), "m.mtl:2: \"x\" is not a number");
    }
}

}  // namespace
}  // namespace vkphong::import
