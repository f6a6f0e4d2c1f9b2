#include "data_uri.h"

#include "import/json_parse.h"

#include <array>
#include <charconv>
#include <stdexcept>

namespace vkphong::import {
namespace {

constexpr std::uint8_t kNotBase64 = 0xFF;

constexpr std::array<std::uint8_t, 256> base64Values() {
    std::array<std::uint8_t, 256> values{};
    values.fill(kNotBase64);
    const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    for (std::uint8_t i = 0; i < 64; ++i) values[static_cast<unsigned char>(digits[i])] = i;
    return values;
}

constexpr std::array<std::uint8_t, 256> kValues = base64Values();

[[noreturn]] void invalidAt(std::size_t at) {
    throw std::runtime_error("invalid base64 at character " + std::to_string(at + 1) + " of the data: URI");
}

constexpr std::string_view kPlaceholder = "vkphong-lifted-data-uri:";

// Where the string whose opening quote is at `open` ends (its closing quote), if it is
// plain ASCII without escapes and long enough to lift.
std::optional<std::size_t> liftableEnd(std::string_view json, std::size_t open) {
    if (open > 0 && json[open - 1] == '\\') return std::nullopt;  // an escaped quote inside a string
    std::size_t at = open + 1;
    while (at < json.size() && json[at] != '"') {
        const auto c = static_cast<unsigned char>(json[at]);
        if (c == '\\' || c < 0x20 || c >= 0x80) return std::nullopt;
        ++at;
    }
    if (at == json.size() || at - open - 1 < kLiftedUriBytes) return std::nullopt;
    return at;
}

}  // namespace

std::optional<std::string_view> LiftedDataUris::find(std::string_view value) const {
    if (!value.starts_with(kPlaceholder)) return std::nullopt;
    std::size_t index = 0;
    const std::string_view digits = value.substr(kPlaceholder.size());
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), index);
    if (error != std::errc() || end != digits.data() + digits.size() || index >= uris.size()) return std::nullopt;
    return uris[index];
}

LiftedDataUris liftDataUris(std::string_view json) {
    LiftedDataUris out;
    std::size_t copied = 0;
    for (std::size_t open = json.find("\"data:"); open != std::string_view::npos; open = json.find("\"data:", open + 1)) {
        const std::optional<std::size_t> close = liftableEnd(json, open);
        if (!close) continue;
        out.json.append(json.substr(copied, open + 1 - copied)).append(kPlaceholder).append(std::to_string(out.uris.size()));
        out.uris.push_back(json.substr(open + 1, *close - open - 1));
        copied = *close;
        open = *close;
    }
    if (!out.uris.empty()) out.json.append(json.substr(copied));
    return out;
}

std::string decodeDataUri(std::string_view uri) {
    const std::size_t comma = uri.find(',');
    if (comma == std::string_view::npos) throw std::runtime_error("a data: URI without a ',' before its data");
    const std::string_view header = uri.substr(0, comma);
    if (!header.ends_with(";base64")) {
        throw std::runtime_error("a data: URI that is not base64 (" + inQuotes(header) +
                                 "): only base64 data: URIs are read");
    }
    const std::string_view text = uri.substr(comma + 1);
    std::size_t end = text.size();
    for (int pad = 0; pad < 2 && end > 0 && text[end - 1] == '='; ++pad) --end;  // '=' only at the end
    if (end < text.size() && text.size() % 4 != 0) invalidAt(comma + 1 + end);  // padding past a group of 4
    std::string out;
    out.reserve(end / 4 * 3 + 2);
    std::uint32_t bits = 0;
    int held = 0;
    for (std::size_t i = 0; i < end; ++i) {
        const std::uint8_t v = kValues[static_cast<unsigned char>(text[i])];
        if (v == kNotBase64) invalidAt(comma + 1 + i);
        bits = bits << 6 | v;
        if (++held == 4) {
            out.push_back(static_cast<char>(bits >> 16));
            out.push_back(static_cast<char>(bits >> 8 & 0xFF));
            out.push_back(static_cast<char>(bits & 0xFF));
            bits = 0;
            held = 0;
        }
    }
    if (held == 1) invalidAt(comma + end);  // a lone last character holds no byte
    if (held >= 2) out.push_back(static_cast<char>(bits >> (6 * held - 8) & 0xFF));
    if (held == 3) out.push_back(static_cast<char>(bits >> 2 & 0xFF));
    return out;
}

}  // namespace vkphong::import
