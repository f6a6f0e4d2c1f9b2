#include "reference_check.h"

#include "compare.h"
#include "errors.h"
#include "output_check.h"

#include <cstdio>

namespace vkphong::app {

std::filesystem::path differencePath(const io::OutputFile& output, const std::filesystem::path& ref) {
    const std::filesystem::path& beside = output.kind() == io::OutputFile::Kind::Replace ? output.given() : ref;
    std::string name = beside.stem().string();
    return std::filesystem::path(beside).replace_filename(name.append("-diff.png"));
}

ReferenceCheck::ReferenceCheck(const ReferenceOptions& reference, const RenderOptions& options,
                               const io::OutputFile& output)
    : options_(reference),
      reference_(render::readPng(reference.ref)),
      diff_(checkedOutput(differencePath(output, reference.ref),
                          {options.scene, options.vert, options.frag, reference.ref})) {
    std::string capture = "the capture (--width, --height)";
    checkSameSize(reference_, reference.ref, options.width, options.height, capture);
}

int ReferenceCheck::finish(std::span<const uint8_t> rgba) const {
    const render::Comparison comparison = render::compareImages(rgba, reference_.rgba, options_.rule);
    std::string what = "the capture and ";
    what.append(options_.ref.string());
    if (!comparison.agree) {
        diff_.write(render::encodePng(reference_.width, reference_.height,
                                      render::differenceImage(rgba, reference_.rgba)));
        std::fprintf(stderr, "vkphong capture: difference image written to %s\n", diff_.given().string().c_str());
    }
    return reportComparison("capture", what, comparison, options_.rule, stderr);
}

}  // namespace vkphong::app
