// vkphong against scene inputs that would hang it or mislead silently (issue 7): mesh and
// scene files that are not regular files, singular transforms, --set values that are
// not numbers or get clamped. One line on stderr each, exit status 2 for bad input.
#include "cli_fixture.h"

#include <sys/stat.h>

namespace vkphong::test {
namespace {

// A scene whose root's children are `children` (JSON node objects, comma separated).
std::string sceneWith(const std::string& children) {
    return R"({"format": "vkphong-scene/1",
      "camera": {"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0]},
      "lighting": {"lights": [{"type": "directional", "to_light": [0, 0, 1]}]},
      "materials": {"m": {"kd": [0.8, 0.8, 0.8]}},
      "root": {"children": [)" + children + "]}}";
}

class SceneSafety : public Cli {
protected:
    fs::path out = dir / "out.png";

    RunResult capture(const fs::path& scene, const std::vector<std::string>& extra = {}) const {
        std::vector<std::string> args{"capture", scene.string(), "-o", out.string(), "--width", "64", "--height", "48"};
        args.insert(args.end(), extra.begin(), extra.end());
        return vkphong(args);
    }
    // Bad input: status 2, exactly one line "vkphong: error: MESSAGE", no image.
    void expectRefused(const RunResult& r, const std::string& message) const {
        EXPECT_EQ(r.status, 2) << r.err;
        EXPECT_EQ(r.err, "vkphong: error: " + message + "\n");
        EXPECT_FALSE(fs::exists(out));
    }
};

const std::string kObjAtDevZero = R"({"geometry": [{"mesh": {"obj": "/dev/zero"}, "material": "m"}]})";

TEST_F(SceneSafety, objThatIsDevZeroIsRefusedBeforeReading) {
    const fs::path scene = write("scene.json", sceneWith(kObjAtDevZero));
    expectRefused(capture(scene),
                  scene.string() + ": root.children[0].geometry[0].mesh.obj: /dev/zero: not a regular file (a character device)");
}

TEST_F(SceneSafety, objThatIsAFifoIsRefusedWithoutBlocking) {
    ASSERT_EQ(::mkfifo((dir / "pipe.obj").c_str(), 0600), 0);
    const fs::path scene = write("scene.json", sceneWith(R"({}, {"geometry": [{"mesh": {"obj": "pipe.obj"}, "material": "m"}]})"));
    expectRefused(capture(scene), scene.string() + ": root.children[1].geometry[0].mesh.obj: " + (dir / "pipe.obj").string() +
                                      ": not a regular file (a FIFO)");
}

TEST_F(SceneSafety, sceneThatIsAFifoIsRefusedWithoutBlocking) {
    ASSERT_EQ(::mkfifo((dir / "pipe.json").c_str(), 0600), 0);
    expectRefused(capture(dir / "pipe.json"), (dir / "pipe.json").string() + ": not a regular file (a FIFO)");
}

TEST_F(SceneSafety, duplicateKeyIsRefusedWithItsPath) {
    const fs::path scene = write("scene.json", sceneWith(R"({"name": "a", "name": "b"})"));
    expectRefused(capture(scene), scene.string() + R"(: root.children[0].name: duplicate key "name")");
}

TEST_F(SceneSafety, singularScaleIsWarnedOnceWithItsPathAndStillRendered) {
    const std::string box = R"("geometry": [{"mesh": "box", "material": "m"}, {"mesh": "sphere", "material": "m"}])";
    const fs::path scene = write("scene.json", sceneWith(R"({)" + box + R"(}, {"transform": [{"translate": [1, 0, 0]},
        {"scale": [1, 0, 1]}], )" + box + R"(, "children": [{)" + box + "}]}"));
    const RunResult r = capture(scene);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "vkphong: warning: " + scene.string() +
                         ": root.children[1].transform[1].scale: singular transform (determinant 0): geometry below is flat\n");
    EXPECT_TRUE(fs::exists(out));
}

TEST_F(SceneSafety, setThatClampsPrintsOneNote) {
    const RunResult r = capture(kRobot, {"--set", "theta=200", "--set", "phi=-1e9", "--set", "psi=10"});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "vkphong: note: --set theta=200: clamped to max 180\n"
                     "vkphong: note: --set phi=-1e9: clamped to min -150\n");
}

TEST_F(SceneSafety, setOfANonNumberSaysTheValueMustBeAFiniteNumber) {
    expectRefused(capture(kRobot, {"--set", "theta=abc"}), "--set theta=abc: the value must be a finite number");
    expectRefused(capture(kRobot, {"--set", "theta=1e400"}), "--set theta=1e400: the value must be a finite number");
}

TEST_F(SceneSafety, anErrorAfterAClampPrintsOnlyTheError) {
    expectRefused(capture(kRobot, {"--set", "theta=200", "--set", "elbow=1"}),
                  "--set elbow: unknown parameter (parameters: theta, phi, psi, h1, h2, h3)");
}

TEST_F(SceneSafety, theShippedScenesLoadWithoutWarningsOrNotes) {
    for (const auto& entry : fs::directory_iterator(VKPHONG_SCENES)) {
        const RunResult r = capture(entry.path());
        EXPECT_EQ(r.status, 0) << entry.path() << "\n" << r.err;
        EXPECT_EQ(r.err, "") << entry.path();
    }
}

// A triangle of three float positions (tri.bin, 36 bytes) whose three UNSIGNED_INT
// indices are read from `indexUri`; `extra` is added to the top-level object.
std::string triangleGltf(const std::string& indexUri, const std::string& extra = "") {
    return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
                    {"bufferView": 1, "componentType": 5125, "count": 3, "type": "SCALAR"}],
      "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 1, "byteLength": 12}],
      "buffers": [{"uri": "tri.bin", "byteLength": 36}, {"uri": ")" + indexUri + R"(", "byteLength": 12}])" + extra + "}";
}

std::string triangleBytes() {
    const float xyz[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    return std::string(reinterpret_cast<const char*>(xyz), sizeof xyz);
}

// Issue 17 item 4: a buffer uri may name any file (/etc/shadow): its bytes are never quoted.
TEST_F(SceneSafety, anIndexReadFromAnotherFilesBytesIsRefusedWithoutQuotingThem) {
    write("tri.bin", triangleBytes());
    write("secret.txt", "root:$6$saltsalt$");  // read as indices 1953460082, ...
    const fs::path model = write("model.gltf", triangleGltf("secret.txt"));
    const RunResult r = capture(model);
    expectRefused(r, model.string() + ": meshes[0].primitives[0].indices: accessors[1]: element 0: index out of range (3 vertices)");
    EXPECT_EQ(r.err.find("1953460082"), std::string::npos);
}

// Issue 17 item 6: a few MB of base64 with a bad tail: one short message naming buffers[0].uri.
TEST_F(SceneSafety, aDataUriWithABadBase64TailIsNamedByItsJsonPathInOneShortLine) {
    write("tri.bin", triangleBytes());
    const std::string payload = std::string(4 << 20, 'A') + "!!!!";
    std::string doc = triangleGltf("tri.bin");
    doc.replace(doc.find("\"uri\": \"tri.bin\", \"byteLength\": 36"), 34,
                "\"uri\": \"data:application/octet-stream;base64," + payload + "\", \"byteLength\": 36");
    const fs::path model = write("model.gltf", doc);
    expectRefused(capture(model), model.string() + ": buffers[0].uri: invalid base64 at character " +
                                      std::to_string(37 + (4 << 20) + 1) + " of the data: URI");
}

TEST_F(SceneSafety, aRemoteUriIsNotFetchedAndSaysSo) {
    write("tri.bin", triangleBytes());
    const fs::path model = write("model.gltf", triangleGltf("https://example.com/i.bin"));
    expectRefused(capture(model),
                  model.string() + ": buffers[1].uri: remote URIs are not fetched (\"https://example.com/i.bin\")");
}

TEST_F(SceneSafety, anEmptyGlbOrOneWithoutTheMagicIsNamedSoNotParsedAsJson) {
    const fs::path empty = write("empty.glb", "");
    expectRefused(capture(empty), empty.string() + ": the file is empty");
    const fs::path text = write("text.glb", "{\"asset\": {\"version\": \"2.0\"}}");
    expectRefused(capture(text), text.string() + ": not a GLB file (it does not start with \"glTF\")");
}

// Issue 17 item 11: tinyobjloader (the reader then) read "nan" as 0 and wrapped indices past INT_MAX.
TEST_F(SceneSafety, objNumbersThatWouldBeReadAsOthersAreRefusedAtTheirLine) {
    const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    const fs::path nan = write("nan.obj", "v nan 1 0\n" + tri + "f 2 3 4\n");
    expectRefused(capture(nan), nan.string() + ":1: \"nan\" is not a number");
    const fs::path wrap = write("wrap.obj", tri + "f 1 2 2147483648\n");
    expectRefused(capture(wrap), wrap.string() + ":4: vertex index \"2147483648\" out of range (3 vertices in the file)");
    const fs::path huge = write("huge.obj", tri + "f 1 2 99999999999999999999\n");
    expectRefused(capture(huge),
                  huge.string() + ":4: vertex index \"99999999999999999999\" out of range (3 vertices in the file)");
}

// A PNG signature and IHDR claiming `width` x `height`, and nothing to decode.
std::string pngHeader(std::uint32_t width, std::uint32_t height) {
    const auto be = [](std::uint32_t v) { return std::string{char(v >> 24), char(v >> 16 & 0xFF), char(v >> 8 & 0xFF), char(v & 0xFF)}; };
    return std::string("\x89PNG\r\n\x1a\n", 8) + be(13) + "IHDR" + be(width) + be(height) +
           std::string("\x08\x06\x00\x00\x00", 5) + be(0);
}

// Issue 17 item 12: the size is read from the header, before a byte is decoded.
TEST_F(SceneSafety, aTextureOverTheBudgetOrTheSideLimitIsRefusedFromItsHeader) {
    write("big.png", pngHeader(16384, 16384));
    write("m.mtl", "newmtl wood\nKd 1 1 1\nmap_Kd big.png\n");
    const fs::path model = write("m.obj", "mtllib m.mtl\nusemtl wood\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/1\n");
    const std::string prefix = model.string() + ": " + (dir / "m.mtl").string() + ":3: map_Kd of \"wood\": " +
                               (dir / "big.png").string() + ": ";
    expectRefused(capture(model), prefix + "16384 x 16384 texels (1024.0 MiB decoded) are over the texture budget of "
                                           "256.0 MiB (set VKPHONG_MAX_TEXTURE_BYTES to raise it)");
    write("big.png", pngHeader(60000, 4));
    expectRefused(capture(model), prefix + "60000 x 4 texels exceed the limit of 16384 on a side");
}

// VKPHONG_MAX_TEXTURE_BYTES sets the budget; a malformed value is refused, not ignored.
TEST_F(SceneSafety, theTextureBudgetIsSetByItsVariableAndAMalformedOneIsRefused) {
    const std::string model = std::string(VKPHONG_SCENES) + "/../../tests/data/gltf/textured_quad.gltf";  // 2 x 2 texels
    const std::vector<std::string> args{"capture", model, "-o", out.string(), "--width", "16", "--height", "16"};
    const std::string at = model + ": materials[0].pbrMetallicRoughness.baseColorTexture: ";
    expectRefused(vkphong(args, {"VKPHONG_MAX_TEXTURE_BYTES=15"}),
                  at + "images[0]: 2 x 2 texels (16 bytes decoded) are over the texture budget of 15 bytes (set "
                       "VKPHONG_MAX_TEXTURE_BYTES to raise it)");
    expectRefused(vkphong(args, {"VKPHONG_MAX_TEXTURE_BYTES=12abc"}),
                  at + "VKPHONG_MAX_TEXTURE_BYTES: expected a positive integer (bytes), got 12abc");
    const RunResult r = vkphong(args, {"VKPHONG_MAX_TEXTURE_BYTES=16"});
    EXPECT_EQ(r.status, 0) << r.err;
}

// Issue 17 item 4: names written on Windows are tried as their base name beside the model.
TEST_F(SceneSafety, aWindowsPathThatDoesNotResolveIsReadAsItsBaseNameWithOneWarning) {
    write("tri.bin", triangleBytes());
    const std::uint32_t indices[3] = {0, 1, 2};
    write("idx.bin", std::string(reinterpret_cast<const char*>(indices), sizeof indices));
    const fs::path model = write("model.gltf", triangleGltf(R"(C:\\models\\idx.bin)"));
    const RunResult r = capture(model);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "vkphong: warning: " + model.string() + ": buffers[1].uri: \"C:\\models\\idx.bin\": no such file; using " +
                         (dir / "idx.bin").string() + " (the name's base name beside the model)\n");
}

// Issue 17, messages: a model moved by 1e38 drew nothing, silently.
TEST_F(SceneSafety, aModelMovedWhereFloatsCannotResolveItIsWarnedNamingTheNode) {
    write("tri.bin", triangleBytes());
    const std::uint32_t indices[3] = {0, 1, 2};
    write("idx.bin", std::string(reinterpret_cast<const char*>(indices), sizeof indices));
    std::string doc = triangleGltf("idx.bin");
    const std::string nodes = R"("nodes": [{"mesh": 0}])";
    doc.replace(doc.find(nodes), nodes.size(), R"("nodes": [{"name": "far", "mesh": 0, "translation": [1e38, 0, 0]}])");
    const fs::path model = write("model.gltf", doc);
    const RunResult r = capture(model);
    EXPECT_NE(r.err.find("vkphong: warning: " + model.string() + ": nodes[0] \"far\": its transform moves its geometry past "
                         "the float range, or so far from the origin that float positions cannot resolve it: it cannot be drawn\n"),
              std::string::npos)
        << r.err;
}

// Issue 17, messages: a glTF camera whose nodes scale it past the float range was blamed
// on --up, which was not given.
TEST_F(SceneSafety, aGltfCameraPlacedPastTheFloatRangeIsNamedNotBlamedOnUp) {
    write("tri.bin", triangleBytes());
    const std::uint32_t indices[3] = {0, 1, 2};
    write("idx.bin", std::string(reinterpret_cast<const char*>(indices), sizeof indices));
    std::string doc = triangleGltf("idx.bin", R"(, "cameras": [{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1}}])");
    const std::string nodes = R"("scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}])";
    doc.replace(doc.find(nodes), nodes.size(),
                R"("scenes": [{"nodes": [0, 1]}], "nodes": [{"mesh": 0}, {"scale": [1e30, 1e30, 1e30], "children": [2]},
                   {"camera": 0, "scale": [1e30, 1e30, 1e30]}])");
    const fs::path model = write("model.gltf", doc);
    // Nor is --up blamed when --eye/--center turn the view along the scene camera's up.
    expectRefused(capture(kRobot, {"--eye", "0,10,0", "--center", "0,0,0"}),
                  "the camera's up is zero, not finite or parallel to its view direction");
    expectRefused(capture(model, {"--gltf-camera", "0"}),
                  "--gltf-camera 0: " + model.string() + ": camera 0 (placed by the model's nodes[2]): its transform gives "
                  "no usable view in float (an eye, direction or up that is not finite, or an up along the view)");
}

}  // namespace
}  // namespace vkphong::test
