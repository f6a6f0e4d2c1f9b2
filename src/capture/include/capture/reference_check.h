// `capture --ref REF.png`: the reference is read and its size and the difference
// image's path checked before rendering; after it, the capture is compared with it by
// compare's rule, and on a mismatch the heat map is written beside the output.
#pragma once

#include "capture/render_options.h"

#include "io/output_file.h"
#include "image/image_compare.h"
#include "image/png_read.h"

#include <filesystem>
#include <span>

namespace vkphong::capture {

struct ReferenceOptions {
    std::filesystem::path ref;  // empty: no comparison
    image::CompareRule rule;
};

// Where the heat map goes: OUT-diff.png beside the output when it is a file (arm.png:
// arm-diff.png), else (`-`, a device, a FIFO) REF-diff.png beside the reference.
std::filesystem::path differencePath(const io::OutputFile& output, const std::filesystem::path& ref);

class ReferenceCheck {
public:
    // Throws (exit status 2) for a reference that is missing, not a PNG, or not
    // `options.width` x `options.height`, and for an unwritable difference path.
    ReferenceCheck(const ReferenceOptions& reference, const RenderOptions& options, const io::OutputFile& output);

    // io::OutputUsageError when the heat map's path is a file the command has read.
    void refuseInputs() const { diff_.refuseInputs(); }

    // Compares, writes the heat map on a mismatch, prints the verdict; 0 or 3.
    int finish(std::span<const uint8_t> rgba) const;

private:
    ReferenceOptions options_;
    image::DecodedPng reference_;
    io::OutputFile diff_;
};

}  // namespace vkphong::capture
