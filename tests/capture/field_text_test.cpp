// Messages about request fields: the library's own words name the field ("eye"); once a
// caller shows fields its way (the command line: "--eye"), every message says so.
#include "capture/field_text.h"

#include "capture/batch/batch_error.h"
#include "camera_placement.h"
#include "capture/errors.h"

#include <gtest/gtest.h>

namespace vkphong::capture {
namespace {

std::string dashed(Field field) { return "--" + fieldName(field); }

// Shows fields as `show` while it lives, then by name again.
struct ShownAs {
    explicit ShownAs(std::function<std::string(Field)> show) { showFieldsAs(std::move(show)); }
    ~ShownAs() { showFieldsAs(fieldName); }
};

TEST(FieldText, showsEachFieldByItsRequestName) {
    EXPECT_EQ(fieldName(Field::ShardCount), "shardCount");
    EXPECT_EQ(fieldName(Field::Progress), "progress");
    EXPECT_EQ(fieldName(Field::Pixel), "pixel");  // the last has one too
    const FieldText text{Field::Eye, "/", Field::Center, ": the eye must differ from the centre"};
    EXPECT_EQ(text.str(), "eye/center: the eye must differ from the centre");
    EXPECT_EQ(text.str(dashed), "--eye/--center: the eye must differ from the centre");
}

TEST(FieldText, appendsTextAndFields) {
    FieldText text = "a.png: the images differ in size: 2 x 2, but ";
    text += {"the capture (", Field::Width, ", ", Field::Height, ")"};
    text += " is 4 x 4";
    EXPECT_EQ(text.str(), "a.png: the images differ in size: 2 x 2, but the capture (width, height) is 4 x 4");
}

TEST(FieldText, errorsNameFieldsAsTheCallerShowsThem) {
    const auto eyeError = [] {
        try {
            parseVector(Field::Eye, "1,2");
        } catch (const UsageError& e) {
            return std::string(e.what());
        }
        return std::string("no UsageError");
    };
    EXPECT_EQ(eyeError(), "eye 1,2: expected X,Y,Z (three finite numbers)");
    {
        const ShownAs options(dashed);
        EXPECT_EQ(eyeError(), "--eye 1,2: expected X,Y,Z (three finite numbers)");
        EXPECT_STREQ(batch::BatchError(FieldText{Field::Sweeps, " x: bad"}).what(), "--sweeps x: bad");
    }
    EXPECT_EQ(eyeError(), "eye 1,2: expected X,Y,Z (three finite numbers)");
}

}  // namespace
}  // namespace vkphong::capture
