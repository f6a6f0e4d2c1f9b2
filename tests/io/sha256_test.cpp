// io::sha256Hex against the NIST example vectors (FIPS 180-2, appendix B) and the
// empty message; a file hashed in pieces as its bytes whole.
#include "io/sha256.h"

#include "test_util.h"

#include <gtest/gtest.h>

#include <string>

namespace vkphong::io {
namespace {

TEST(Sha256, emptyMessage) {
    EXPECT_EQ(sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST(Sha256, nistOneBlockMessage) {
    EXPECT_EQ(sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(Sha256, nistTwoBlockMessage) {
    EXPECT_EQ(sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
              "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST(Sha256, nistMillionAs) {
    EXPECT_EQ(sha256Hex(std::string(1000000, 'a')),
              "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, bytesAreHashedNotCharacters) {  // a NUL inside is part of the message
    EXPECT_NE(sha256Hex(std::string("a\0b", 3)), sha256Hex("a"));
}

// Over several of the 64 KiB pieces the file is read in, and not a multiple of them.
TEST(Sha256, fileHashedInPiecesIsItsBytesHashedWhole) {
    const test::TempDir dir;
    std::string bytes;
    for (int i = 0; i < 300000; ++i) bytes.push_back(static_cast<char>(i * 7 % 251));
    EXPECT_EQ(sha256HexOfFile(dir.write("a.bin", bytes)), sha256Hex(bytes));
    EXPECT_EQ(sha256HexOfFile(dir.write("empty", "")), sha256Hex(""));
}

}  // namespace
}  // namespace vkphong::io
