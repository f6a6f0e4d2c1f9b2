#include "image/png_text_read.h"

#include "png_chunks.h"

#include <optional>

namespace vkphong::image {
namespace {

// The text of one chunk, or why it is left out.
struct ChunkText {
    PngText text;
    std::string problem;  // empty: the text is good
};

// Splits "FIELD\0rest" off `data`; nullopt when there is no NUL.
std::optional<std::string_view> takeField(std::string_view& data) {
    const std::size_t nul = data.find('\0');
    if (nul == data.npos) return std::nullopt;
    const std::string_view field = data.substr(0, nul);
    data.remove_prefix(nul + 1);
    return field;
}

std::string overLimit() { return "its text is over the " + std::to_string(kMaxPngTextBytes) + "-byte limit"; }

// The value as stored: plain, or a zlib stream (compression method 0, the only one).
void takeValue(std::string_view data, bool compressed, char method, ChunkText& chunk) {
    if (!compressed) {
        if (data.size() > kMaxPngTextBytes) chunk.problem = overLimit();
        else chunk.text.value = data;
        return;
    }
    if (method != 0) {
        chunk.problem = "its compression method is not deflate";
        return;
    }
    const Inflated inflated = inflateZlib({&data, 1}, kMaxPngTextBytes, &chunk.text.value);
    if (inflated.status == Inflated::Status::OverLimit) chunk.problem = overLimit();
    if (inflated.status == Inflated::Status::Corrupt) chunk.problem = "its text does not inflate (corrupt)";
}

// tEXt: keyword, NUL, text. zTXt: keyword, NUL, method, zlib stream. iTXt: keyword,
// NUL, compressed flag, method, language, NUL, translated keyword, NUL, text.
ChunkText chunkText(const PngChunk& chunk) {
    ChunkText result;
    std::string_view data = chunk.data;
    const std::optional<std::string_view> key = takeField(data);
    if (!key || key->empty()) {
        result.problem = "it has no keyword";
        return result;
    }
    result.text.key = *key;
    if (chunk.type == "tEXt") {
        takeValue(data, false, 0, result);
        return result;
    }
    const std::size_t header = chunk.type == "zTXt" ? 1 : 2;  // method; or flag and method
    if (data.size() < header) {
        result.problem = "it ends before its text";
        return result;
    }
    const bool compressed = chunk.type == "zTXt" || data[0] == 1;
    const char method = data[header - 1];
    data.remove_prefix(header);
    if (chunk.type == "iTXt" && (!takeField(data) || !takeField(data))) {  // language, translated keyword
        result.problem = "it ends before its text";
        return result;
    }
    takeValue(data, compressed, method, result);
    return result;
}

}  // namespace

PngTextChunks readPngText(std::string_view png) {
    const PngChunks walk = walkPngChunks(png);
    PngTextChunks text;
    for (const PngChunk& chunk : walk.chunks) {
        if (chunk.type != "tEXt" && chunk.type != "zTXt" && chunk.type != "iTXt") continue;
        ChunkText read = chunkText(chunk);
        if (read.problem.empty()) {
            text.text.push_back(std::move(read.text));
            continue;
        }
        std::string note(chunk.type);
        if (!read.text.key.empty()) note.append(" \"").append(read.text.key).append("\"");
        text.leftOut.push_back(note.append(": ").append(read.problem));
    }
    if (!walk.ended)
        text.damage = "a truncated or corrupt PNG (at byte " + std::to_string(walk.badOffset) +
                      ": a chunk that runs past the end or fails its CRC)";
    return text;
}

}  // namespace vkphong::image
