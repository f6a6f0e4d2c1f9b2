// The scene file parsed by simdjson (internal to the scene library): the fast first try
// of every load, for the files import::parseJson accepts. It refuses whatever that parse
// would refuse, and more (a byte-order mark, a NUL after the document, integers beyond
// 64 bits): the loader then parses with nlohmann, whose messages name the problem.
#pragma once

#include "json_value.h"

#include <optional>
#include <string_view>

namespace vkphong::scenefile {

// Readable bytes after a text that let simdjson read it in place (what they hold does
// not matter); without them it parses a padded copy.
inline constexpr std::size_t kFastPadding = simdjson::SIMDJSON_PADDING;

class FastDocument {
public:
    // `padded`: kFastPadding bytes after `text` may be read.
    explicit FastDocument(std::string_view text, bool padded = false);
    FastDocument(const FastDocument&) = delete;  // elements point into the parser
    FastDocument& operator=(const FastDocument&) = delete;

    // The document's root, or nothing when simdjson refused the text or it nests deeper
    // than import::kMaxJsonDepth or gives a key twice in one object (comments aside).
    const std::optional<JsonValue>& root() const { return root_; }

private:
    simdjson::dom::parser parser_;
    std::optional<JsonValue> root_;
};

}  // namespace vkphong::scenefile
