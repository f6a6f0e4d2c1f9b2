// The provenance chunks a capture writes: which keys, in which order, and the exact form
// of each value (parameters and shading as compact JSON, the command as a shell line).
// No device: the chunks that name one are in metadata_device_test.cpp.
#include "capture/metadata.h"

#include "capture/version.h"

#include <gtest/gtest.h>

namespace vkphong::capture {
namespace {

TEST(Metadata, parametersInFileOrderInShortestForm) {
    EXPECT_EQ(parametersJson({{"theta", 60.0f}, {"phi", 0.1f}, {"psi", -1.5f}}),
              "{\"theta\":60,\"phi\":0.1,\"psi\":-1.5}");
    EXPECT_EQ(parametersJson({}), "{}");
}

TEST(Metadata, shadingNamesItsFourWords) {
    EXPECT_EQ(shadingJson({}, scene::ColorEncoding::Linear),
              "{\"mode\":\"diffuse\",\"interpolation\":\"phong\",\"term\":\"all\",\"color\":\"linear\"}");
    EXPECT_EQ(shadingJson({render::ShadingMode::Blinn, render::Interpolation::Gouraud, render::Term::Emissive},
                          scene::ColorEncoding::Srgb),
              "{\"mode\":\"blinn\",\"interpolation\":\"gouraud\",\"term\":\"ke\",\"color\":\"srgb\"}");
}

TEST(Metadata, theCommandReadsBackInAShell) {
    EXPECT_EQ(shellQuoted({"vkphong", "capture", "--set", "theta=30", "-o", "out/a_1.png"}),
              "vkphong capture --set theta=30 -o out/a_1.png");
    EXPECT_EQ(shellQuoted({"-o", "my frames/a.png", "it's", ""}), "-o 'my frames/a.png' 'it'\\''s' ''");
    EXPECT_EQ(shellQuoted({"$HOME", "a;b"}), "'$HOME' 'a;b'");
}

}  // namespace
}  // namespace vkphong::capture
