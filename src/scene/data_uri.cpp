#include "data_uri.h"

#include "json_parse.h"

#include <array>
#include <stdexcept>

namespace vkphong::scene {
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

}  // namespace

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
    if (end % 4 == 1) invalidAt(comma + end);  // a lone last character holds no byte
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
    if (held >= 2) out.push_back(static_cast<char>(bits >> (6 * held - 8) & 0xFF));
    if (held == 3) out.push_back(static_cast<char>(bits >> 2 & 0xFF));
    return out;
}

}  // namespace vkphong::scene
