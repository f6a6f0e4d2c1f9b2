#include "capture/batch/output_pattern.h"

#include "capture/batch/batch_error.h"

#include <string_view>
#include <utility>

namespace vkphong::batch {
namespace {

constexpr const char* kNeedsOne =
    "a batch output needs one %d or %0Nd (N 1..9) for the frame number, or - for raw frames";

[[noreturn]] void fail(capture::Field field, const std::string& text, const char* what) {
    throw BatchError({field, " " + text + ": " + what});
}

// The conversion at text[at] == '%': its length and width (0 for %d), or 0 length when
// it is none of %d and %0Nd.
struct Conversion {
    std::size_t length = 0;
    int width = 0;
};
Conversion conversionAt(std::string_view text, std::size_t at) {
    const std::string_view rest = text.substr(at + 1);
    if (rest.starts_with('d')) return {2, 0};
    if (rest.size() >= 3 && rest[0] == '0' && rest[1] >= '1' && rest[1] <= '9' && rest[2] == 'd')
        return {4, rest[1] - '0'};
    return {};
}

}  // namespace

OutputPattern::OutputPattern(std::string text, capture::Field field) : text_(std::move(text)) {
    bool found = false;
    std::string* part = &prefix_;
    for (std::size_t i = 0; i < text_.size(); ++i) {
        if (text_[i] != '%') {
            *part += text_[i];
            continue;
        }
        if (i + 1 < text_.size() && text_[i + 1] == '%') {
            *part += '%';
            ++i;
            continue;
        }
        const Conversion conversion = conversionAt(text_, i);
        if (conversion.length == 0) fail(field, text_, "only %d or %0Nd (N 1..9) may follow %; %% is a literal %");
        if (found) fail(field, text_, "a batch output needs one %d or %0Nd, not two");
        found = true;
        width_ = conversion.width;
        zeroPad_ = conversion.width > 0;
        part = &suffix_;
        i += conversion.length - 1;
    }
    if (!found) fail(field, text_, kNeedsOne);
}

std::string OutputPattern::path(std::size_t index) const {
    std::string number = std::to_string(index);
    if (zeroPad_ && number.size() < std::size_t(width_)) number.insert(0, std::size_t(width_) - number.size(), '0');
    return std::string(prefix_).append(number).append(suffix_);
}

}  // namespace vkphong::batch
