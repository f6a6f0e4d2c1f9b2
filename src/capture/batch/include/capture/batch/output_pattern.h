// A batch's output name: one printf-style `%d` or `%0Nd` (N 1..9) that becomes the frame
// number, `%%` for a literal percent sign (docs/cli.md, "Additions").
#pragma once

#include "capture/field_text.h"

#include <cstddef>
#include <string>

namespace vkphong::batch {

class OutputPattern {
public:
    // Throws BatchError when `text` holds no frame number, two of them, or another
    // conversion ("frames/%s.png": "--output: ... only %d or %0Nd"), naming `field`.
    explicit OutputPattern(std::string text, capture::Field field = capture::Field::Output);

    std::string path(std::size_t index) const;  // "out/%04d.png", 7 -> "out/0007.png"
    const std::string& text() const { return text_; }

private:
    std::string text_, prefix_, suffix_;  // prefix and suffix with %% already made %
    int width_ = 0;                       // 0: %d
    bool zeroPad_ = false;
};

}  // namespace vkphong::batch
