#include "capture/compare.h"

#include "capture/errors.h"
#include "capture/output_check.h"

#include <cstdio>
#include <optional>

namespace vkphong::capture {
namespace {

std::string sizeText(image::PngSize size) {
    std::string text = std::to_string(size.width);
    return text.append(" x ").append(std::to_string(size.height));
}

}  // namespace

void checkSameSize(image::PngSize image, const std::filesystem::path& path, image::PngSize size,
                   const FieldText& other) {
    if (image.width == size.width && image.height == size.height) return;
    FieldText message = path.string() + ": the images differ in size: " + sizeText(image) + ", but ";
    message += other;
    message += " is " + sizeText(size);
    throw UsageError(message);
}

std::string comparisonSummary(const image::Comparison& c, const image::CompareRule& rule) {
    char text[256];
    std::snprintf(text, sizeof text,
                  "%llu of %llu pixels (fraction %.6g) differ by more than %d, at most %.6g allowed; "
                  "mean difference %.4f, max difference %d",
                  static_cast<unsigned long long>(c.overTolerance), static_cast<unsigned long long>(c.pixels),
                  c.fraction, rule.tolerance, rule.maxFraction, c.meanDifference, c.maxDifference);
    return text;
}

int reportComparison(const char* command, const std::string& what, const image::Comparison& comparison,
                     const image::CompareRule& rule, std::FILE* agreeTo) {
    const std::string summary = comparisonSummary(comparison, rule);
    if (comparison.agree) {
        std::fprintf(agreeTo, "vkphong %s: %s agree: %s\n", command, what.c_str(), summary.c_str());
        return kExitOk;
    }
    std::fprintf(stderr, "vkphong %s: %s differ: %s\n", command, what.c_str(), summary.c_str());
    return kExitImagesDiffer;
}

int runCompare(const CompareOptions& options) {
    // The heat map's path is checked before the work, and may not be either input.
    const std::optional<io::OutputFile> diff =
        options.diff.empty() ? std::nullopt : std::optional(checkedOutput(options.diff, {options.a, options.b}));
    // Both headers first: two sizes that differ, or one over the limit, cost no decoding.
    const image::PngFile aFile = image::openPng(options.a), bFile = image::openPng(options.b);
    checkSameSize(bFile.size, options.b, aFile.size, options.a.string());
    const image::DecodedPng a = image::decodePng(aFile), b = image::decodePng(bFile);
    const image::Comparison comparison = image::compareImages(a.rgba, b.rgba, options.rule);
    if (diff) diff->write(image::encodePng(a.width, a.height, image::differenceImage(a.rgba, b.rgba)));
    std::string what = options.a.string();
    what.append(" and ").append(options.b.string());
    // With `--diff -` stdout is the heat map: the verdict goes to stderr then.
    const bool diffOnStdout = diff && diff->kind() == io::OutputFile::Kind::Stdout;
    return reportComparison("compare", what, comparison, options.rule, diffOnStdout ? stderr : stdout);
}

}  // namespace vkphong::capture
