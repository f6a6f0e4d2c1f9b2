// `vkphong compare A.png B.png`: do two images agree, by docs/cli.md's rule? Exit 0 when
// they do, 3 when they differ (the figures on stderr), 2 on bad input.
#pragma once

#include "capture/field_text.h"

#include "image/image_compare.h"
#include "image/png_read.h"

#include <cstdio>
#include <filesystem>
#include <string>

namespace vkphong::capture {

struct CompareOptions {
    std::filesystem::path a, b;
    image::CompareRule rule;
    std::filesystem::path diff;  // --diff OUT.png: the heat map; empty = none
};

int runCompare(const CompareOptions& options);

// UsageError naming both images and their sizes unless `image` (the header of `path`)
// is `size`, the size of `other` (a file, or the capture's width and height fields).
// Checked before either image is decoded.
void checkSameSize(image::PngSize image, const std::filesystem::path& path, image::PngSize size,
                   const FieldText& other);

// "12 of 57600 pixels (fraction 0.000208333) differ by more than 0, at most 0 allowed;
// mean difference 0.0213, max difference 187": the figures both compare and
// capture --ref print.
std::string comparisonSummary(const image::Comparison& comparison, const image::CompareRule& rule);

// Prints the verdict ("agree" to `agreeTo`, "differ" to stderr) and returns the exit
// status. capture says "agree" on stderr, since its stdout may be the PNG (`-o -`).
int reportComparison(const char* command, const std::string& what, const image::Comparison& comparison,
                     const image::CompareRule& rule, std::FILE* agreeTo);

}  // namespace vkphong::capture
