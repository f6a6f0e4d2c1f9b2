#include "capture/instrument_outputs.h"

#include "batch/batch_text.h"
#include "capture/errors.h"
#include "capture/output_check.h"

#include "image/png_grey16.h"
#include "io/sha256.h"
#include "scene/draw_names.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <string_view>

namespace vkphong::capture {
namespace {

constexpr uint32_t kMaxSample = 65535;

float depthOf(const glm::uvec2& pixel) { return std::bit_cast<float>(pixel.y); }
bool covered(const glm::uvec2& pixel) { return pixel.x != 0; }

std::string sha256Of(std::span<const uint8_t> bytes) {
    return io::sha256Hex(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

void refuseFor(const std::filesystem::path& file, Field field, const RenderOptions& options) {
    if (file.empty()) return;
    if (file == "-")
        throw UsageError({field, " -: not standard output (give a file; the ID image has a legend beside it)"});
    // The instrument pass draws the scene with the built-in shaders: a custom one may
    // move vertices or discard fragments, and the images would not be of its picture.
    if (!options.vert.empty())
        throw UsageError({field, ": not with --vert (the depth and ID images are drawn with the built-in shaders)"});
    if (!options.frag.empty())
        throw UsageError({field, ": not with --frag (the depth and ID images are drawn with the built-in shaders)"});
}

std::vector<image::PngText> withText(std::vector<image::PngText> text, std::initializer_list<image::PngText> more) {
    text.insert(text.end(), more);
    return text;
}

}  // namespace

std::filesystem::path legendPath(const std::filesystem::path& ids) {
    std::filesystem::path legend = ids;
    return legend.replace_extension(".json");
}

void checkInstrumentRequest(const InstrumentFiles& files, const RenderOptions& options) {
    refuseFor(files.depth, Field::OutputDepth, options);
    refuseFor(files.ids, Field::OutputIds, options);
}

InstrumentOutputs checkedInstrumentOutputs(const std::filesystem::path& depth, const std::filesystem::path& ids,
                                           const RenderOptions& options) {
    InstrumentOutputs outputs;
    if (!depth.empty()) outputs.depth.emplace(checkedOutput(depth, options));
    if (!ids.empty()) {
        outputs.ids.emplace(checkedOutput(ids, options));
        outputs.legend.emplace(checkedOutput(legendPath(ids), options));
    }
    return outputs;
}

void refuseSharedFiles(const io::OutputFile& output, const InstrumentOutputs& outputs) {
    struct Named {
        FieldText option;
        const io::OutputFile* file;
    };
    std::vector<Named> files{{{Field::Output}, &output}};
    if (outputs.depth) files.push_back({{Field::OutputDepth}, &*outputs.depth});
    if (outputs.ids) files.push_back({{Field::OutputIds}, &*outputs.ids});
    if (outputs.legend) files.push_back({{Field::OutputIds, "'s legend"}, &*outputs.legend});
    // Absolute first: libstdc++ leaves a relative path whose first part is new as given.
    const auto resolved = [](const io::OutputFile* file) {
        std::error_code error;
        return std::filesystem::weakly_canonical(std::filesystem::absolute(file->target(), error), error);
    };
    const auto same = [&](const io::OutputFile* a, const io::OutputFile* b) { return resolved(a) == resolved(b); };
    for (std::size_t i = 0; i < files.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
            if (same(files[i].file, files[j].file)) {
                FieldText text = files[i].option;
                text += FieldText{std::string(" ").append(files[i].file->given().string()).append(": the same file as ")};
                text += files[j].option;
                throw UsageError(text);
            }
}

void checkIdCapacity(std::size_t draws) {
    if (draws <= kMaxSample) return;
    throw UsageError({Field::OutputIds, std::string(": the scene has ")
                                            .append(std::to_string(draws))
                                            .append(" draws; a 16-bit ID image holds index + 1 of at most 65535 "
                                                    "(0 is the background)")});
}

DepthRange depthRange(float near, float far, std::span<const glm::uvec2> instruments) {
    if (std::isfinite(far)) return {near, far};
    float deepest = -std::numeric_limits<float>::infinity();
    for (const glm::uvec2& pixel : instruments)
        if (covered(pixel)) deepest = std::max(deepest, depthOf(pixel));
    return {near, deepest > near ? deepest : near + 1.0f};
}

std::vector<uint16_t> depthSamples(std::span<const glm::uvec2> instruments, DepthRange range) {
    std::vector<uint16_t> samples(instruments.size(), uint16_t(kMaxSample));
    // In double, so a depth the formula puts at k gives k exactly (no float rounding).
    const double scale = double(kMaxSample) / (double(range.far) - double(range.near));
    for (std::size_t i = 0; i < instruments.size(); ++i) {
        if (!covered(instruments[i])) continue;
        const double value = std::round((double(depthOf(instruments[i])) - range.near) * scale);
        samples[i] = uint16_t(std::clamp(value, 0.0, double(kMaxSample)));
    }
    return samples;
}

std::vector<uint16_t> idSamples(std::span<const glm::uvec2> instruments) {
    std::vector<uint16_t> samples(instruments.size());
    for (std::size_t i = 0; i < instruments.size(); ++i)
        samples[i] = uint16_t(std::min(instruments[i].x, kMaxSample));
    return samples;
}

std::string idLegendJson(const scene::Scene& scene, const std::vector<std::string>& nodePaths,
                         const scene::DrawList& draws) {
    // One entry a line, so the legend reads (and diffs) as a table.
    std::string json = "{\"background\": 0, \"ids\": [";
    for (std::size_t i = 0; i < draws.size(); ++i) {
        const scene::DrawNames names = scene::drawNames(scene, nodePaths, draws[i]);
        const nlohmann::ordered_json entry{{"index", i + 1},          {"draw", i},
                                           {"node", names.node},      {"geometry", names.geometry},
                                           {"mesh", names.mesh},      {"material", names.material}};
        // A name need not be UTF-8 (a glTF file's may not be): an invalid byte becomes U+FFFD.
        json.append(i ? ",\n  " : "\n  ").append(entry.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
    }
    return json.append(draws.empty() ? "]}\n" : "\n]}\n");
}

WrittenInstruments writeInstruments(const InstrumentOutputs& outputs, const InstrumentFrame& frame) {
    WrittenInstruments written;
    if (outputs.depth) {
        const DepthRange range = depthRange(frame.near, frame.far, frame.pixels);
        const std::vector<image::PngText> text = withText(
            frame.text, {{"vkphong.near", batch::shortestText(range.near)}, {"vkphong.far", batch::shortestText(range.far)}});
        const std::vector<uint8_t> png =
            image::encodeGrey16Png(frame.width, frame.height, depthSamples(frame.pixels, range), text);
        outputs.depth->write(png);
        written.depthSha256 = sha256Of(png);
    }
    if (outputs.ids) {
        const std::string legendName = outputs.legend->given().filename().string();
        const std::vector<uint8_t> png = image::encodeGrey16Png(frame.width, frame.height, idSamples(frame.pixels),
                                                                withText(frame.text, {{"vkphong.legend", legendName}}));
        // The legend first: an ID image on disk always has its legend beside it.
        const std::span legend(reinterpret_cast<const uint8_t*>(frame.legend.data()), frame.legend.size());
        outputs.legend->write(legend);
        written.legendSha256 = sha256Of(legend);
        outputs.ids->write(png);
        written.idsSha256 = sha256Of(png);
    }
    return written;
}

}  // namespace vkphong::capture
