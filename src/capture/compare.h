// `vkphong compare A.png B.png`: do two images agree, by docs/cli.md's rule? Exit 0 when
// they do, 3 when they differ (the figures on stderr), 2 on bad input.
#pragma once

#include "image/image_compare.h"
#include "image/png_read.h"

#include <cstdio>
#include <filesystem>
#include <string>

namespace vkphong::capture {

struct CompareOptions {
    std::filesystem::path a, b;
    render::CompareRule rule;
    std::filesystem::path diff;  // --diff OUT.png: the heat map; empty = none
};

int runCompare(const CompareOptions& options);

// UsageError naming both files and their sizes unless `image` (the header of `path`)
// is `size`, the size of `other`. Checked before either image is decoded.
void checkSameSize(render::PngSize image, const std::filesystem::path& path, render::PngSize size,
                   const std::filesystem::path& other);

// "12 of 57600 pixels (fraction 0.000208333) differ by more than 0, at most 0 allowed;
// mean difference 0.0213, max difference 187": the figures both compare and
// capture --ref print.
std::string comparisonSummary(const render::Comparison& comparison, const render::CompareRule& rule);

// Prints the verdict ("agree" to `agreeTo`, "differ" to stderr) and returns the exit
// status. capture says "agree" on stderr, since its stdout may be the PNG (`-o -`).
int reportComparison(const char* command, const std::string& what, const render::Comparison& comparison,
                     const render::CompareRule& rule, std::FILE* agreeTo);

}  // namespace vkphong::capture
