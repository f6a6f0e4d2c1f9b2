#include "io/sha256.h"

#include "io/input_file.h"

#include <nettle/sha2.h>

#include <cstdint>

namespace vkphong::io {

namespace {

void update(sha256_ctx& context, std::string_view bytes) {
    sha256_update(&context, bytes.size(), reinterpret_cast<const std::uint8_t*>(bytes.data()));
}

std::string hexDigest(sha256_ctx& context) {
    std::uint8_t digest[SHA256_DIGEST_SIZE];
    sha256_digest(&context, sizeof digest, digest);
    static constexpr char kHex[] = "0123456789abcdef";
    std::string hex;
    hex.reserve(2 * sizeof digest);
    for (std::uint8_t byte : digest) {
        hex.push_back(kHex[byte >> 4]);
        hex.push_back(kHex[byte & 15]);
    }
    return hex;
}

}  // namespace

std::string sha256Hex(std::string_view bytes) {
    sha256_ctx context;
    sha256_init(&context);
    update(context, bytes);
    return hexDigest(context);
}

std::string sha256HexOfFile(const std::filesystem::path& path) {
    sha256_ctx context;
    sha256_init(&context);
    readInputFileInPieces(path, [&context](std::string_view piece, std::uint64_t) { update(context, piece); });
    return hexDigest(context);
}

}  // namespace vkphong::io
