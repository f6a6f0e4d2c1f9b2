#include "fast_document.h"

#include "io/huge_pages.h"

#include <algorithm>
#include <array>
#include <vector>

namespace vkphong::scenefile {
namespace {

// What import::parseJson refuses in a document nlohmann parses (its DocumentCheck), on
// simdjson's document: containers nested deeper than kMaxJsonDepth, and a key given
// twice in one object, except comment keys and anything inside a comment's value.
class Check {
public:
    bool accepts(simdjson::dom::element e, std::size_t level, bool ignored) {
        if (e.is_array()) {
            if (level >= import::kMaxJsonDepth) return false;
            const simdjson::dom::array array = e.get_array().value_unsafe();  // held: see JsonValue::each
            for (const simdjson::dom::element item : array)
                if (!accepts(item, level + 1, ignored)) return false;
            return true;
        }
        if (!e.is_object()) return true;
        if (level >= import::kMaxJsonDepth) return false;
        const simdjson::dom::object object = e.get_object().value_unsafe();
        if (!ignored && repeatsAKey(object)) return false;
        for (const simdjson::dom::key_value_pair m : object)
            if (!accepts(m.value, level + 1, ignored || import::isComment(m.key))) return false;
        return true;
    }

private:
    // Short objects (a node's five keys) compare pairwise in a local array; long ones (a
    // thousand materials) sort in `keys_`, which is reused.
    bool repeatsAKey(const simdjson::dom::object& object) {
        if (object.size() < 2) return false;
        std::array<std::string_view, kPairwise> shortKeys;
        std::size_t n = 0;
        keys_.clear();
        for (const simdjson::dom::key_value_pair m : object) {
            if (import::isComment(m.key)) continue;
            if (n < kPairwise) shortKeys[n] = m.key;
            else keys_.push_back(m.key);
            ++n;
        }
        if (n > kPairwise) {
            keys_.insert(keys_.end(), shortKeys.begin(), shortKeys.end());
            std::sort(keys_.begin(), keys_.end());
            return std::adjacent_find(keys_.begin(), keys_.end()) != keys_.end();
        }
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = i + 1; j < n; ++j)
                if (shortKeys[i] == shortKeys[j]) return true;
        return false;
    }

    static constexpr std::size_t kPairwise = 16;
    std::vector<std::string_view> keys_;
};

// The parser's three buffers for a text of `bytes`, allocated before the parse (which
// then keeps them) so that they get huge pages: simdjson sizes them from the text and
// writes them as it parses, for a 10 MB scene some 45 MB, 11,000 small-page faults (the
// largest part of the fast parse's). The sizes advised are lower bounds of what
// simdjson::dom::document::allocate and stage 1 allocate (an index and a tape word per
// byte, 5/3 of a byte of strings per byte), so each advice stays inside its buffer.
bool allocate(simdjson::dom::parser& parser, std::size_t bytes) {
    // simdjson's own depth limit above the check's, so that the check alone decides.
    if (parser.allocate(bytes, import::kMaxJsonDepth + 1) != simdjson::SUCCESS) return false;
    if (parser.doc.allocate(bytes) != simdjson::SUCCESS) return false;
    io::adviseHugePages(parser.doc.tape.get(), bytes * sizeof(std::uint64_t));
    io::adviseHugePages(parser.doc.string_buf.get(), bytes / 3 * 5);
    io::adviseHugePages(parser.implementation->structural_indexes.get(), bytes * sizeof(std::uint32_t));
    return true;
}

}  // namespace

FastDocument::FastDocument(std::string_view text, bool padded) {
    if (!allocate(parser_, text.size())) return;
    simdjson::dom::element root;
    if (parser_.parse(text.data(), text.size(), !padded).get(root) != simdjson::SUCCESS) return;
    if (Check().accepts(root, 0, false)) root_.emplace(root);
}

}  // namespace vkphong::scenefile
