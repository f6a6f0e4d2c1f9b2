// glTF data: URIs decoded in one pass, and long ones lifted out of the JSON text before it
// is parsed, with the document and its messages what they would be without the lifting.
#include "data_uri.h"
#include "scenefile/model_scene.h"

#include "test_util.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace vkphong::import {
namespace {

std::string errorOf(std::string_view uri) {
    try {
        (void)decodeDataUri(uri);
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "(decoded)";
}

TEST(DataUris, base64IsDecodedWithOrWithoutPaddingAndTheFirstBadCharacterIsNamed) {
    EXPECT_EQ(decodeDataUri("data:application/octet-stream;base64,QUJD"), "ABC");
    EXPECT_EQ(decodeDataUri("data:;base64,QUI="), "AB");
    EXPECT_EQ(decodeDataUri("data:;base64,QUI"), "AB");
    EXPECT_EQ(decodeDataUri("data:;base64,QQ=="), "A");
    EXPECT_EQ(errorOf("data:;base64,QUJD!UJD"), "invalid base64 at character 18 of the data: URI");
    EXPECT_EQ(errorOf("data:;base64,QUJDQ"), "invalid base64 at character 18 of the data: URI");  // a lone last one
    EXPECT_EQ(errorOf("data:;base64,QU=JD"), "invalid base64 at character 16 of the data: URI");
    EXPECT_EQ(errorOf("data:text/plain,hello"), "a data: URI that is not base64 (\"data:text/plain\"): only base64 data: "
                                                "URIs are read");
}

TEST(DataUris, onlyLongPlainUrisAreLiftedAndEachPlaceholderGivesItsUriBack) {
    const std::string payload(kLiftedUriBytes, 'A');
    const std::string text = R"({"a": "data:;base64,)" + payload + R"(", "b": "data:;base64,QUJD", "c": "\"data:)" + payload +
                             R"(", "d": "data:;base64,)" + payload + "\"}";
    const LiftedDataUris lifted = liftDataUris(text);
    ASSERT_EQ(lifted.uris.size(), 2u);  // not the short one, nor one after an escaped quote
    EXPECT_EQ(lifted.json, R"({"a": "vkphong-lifted-data-uri:0", "b": "data:;base64,QUJD", "c": "\"data:)" + payload +
                               R"(", "d": "vkphong-lifted-data-uri:1"})");
    EXPECT_EQ(lifted.find("vkphong-lifted-data-uri:1"), std::optional<std::string_view>("data:;base64," + payload));
    EXPECT_EQ(lifted.find("vkphong-lifted-data-uri:2"), std::nullopt);
    EXPECT_EQ(lifted.find("data:;base64,QUJD"), std::nullopt);
    EXPECT_TRUE(liftDataUris(R"({"a": "data:)" + payload + "\u00e9\"}").uris.empty());  // not ASCII: the parser checks it
}

TEST(DataUris, aSyntaxErrorAfterALiftedUriIsAtTheFilesLineAndColumn) {
    const test::TempDir dir;
    const std::string payload(kLiftedUriBytes, 'A');
    const std::string text = R"({"buffers": [{"uri": "data:;base64,)" + payload + R"("}] x})";
    const auto file = dir.write("m.gltf", text);
    try {
        (void)scenefile::sceneForModel(file);
        ADD_FAILURE() << "accepted";
    } catch (const std::runtime_error& e) {
        const std::string column = std::to_string(text.find(" x") + 2);  // the x's, 1-based, in the file as written
        // nlohmann quotes the token it stopped in, here the whole URI: cut to 80 characters.
        EXPECT_EQ(std::string(e.what()), file.string() + ":1:" + column + ": syntax error: invalid literal; last read: '\"data:;" +
                                             "base64," + std::string(80 - 14, 'A') + "...'; expected '}'");
    }
}

}  // namespace
}  // namespace vkphong::import
