#include "capture/reference_check.h"

#include "capture/compare.h"
#include "capture/errors.h"
#include "capture/output_check.h"

#include <cstdio>

namespace vkphong::capture {
namespace {

// The reference, its size checked from its header before its pixels are decoded.
image::DecodedPng decodedReference(const std::filesystem::path& ref, const RenderOptions& options) {
    const image::PngFile file = image::openPng(ref);
    checkSameSize(file.size, ref, {options.width, options.height},
                  {"the capture (", Field::Width, ", ", Field::Height, ")"});
    return image::decodePng(file);
}

}  // namespace

std::filesystem::path differencePath(const io::OutputFile& output, const std::filesystem::path& ref) {
    const std::filesystem::path& beside = output.kind() == io::OutputFile::Kind::Replace ? output.given() : ref;
    std::string name = beside.stem().string();
    return std::filesystem::path(beside).replace_filename(name.append("-diff.png"));
}

ReferenceCheck::ReferenceCheck(const ReferenceOptions& reference, const RenderOptions& options,
                               const io::OutputFile& output)
    : options_(reference),
      reference_(decodedReference(reference.ref, options)),
      diff_(checkedOutput(differencePath(output, reference.ref),
                          {options.scene, options.vert, options.frag, reference.ref})) {}

int ReferenceCheck::finish(std::span<const uint8_t> rgba) const {
    const image::Comparison comparison = image::compareImages(rgba, reference_.rgba, options_.rule);
    std::string what = "the capture and ";
    what.append(options_.ref.string());
    if (!comparison.agree) {
        diff_.write(image::encodePng(reference_.width, reference_.height,
                                      image::differenceImage(rgba, reference_.rgba)));
        std::fprintf(stderr, "vkphong capture: difference image written to %s\n", diff_.given().string().c_str());
    }
    return reportComparison("capture", what, comparison, options_.rule, stderr);
}

}  // namespace vkphong::capture
