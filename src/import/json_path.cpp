#include "import/json_path.h"

#include <vector>

namespace vkphong::import {

struct JsonPath::Segment {
    std::shared_ptr<const Segment> parent;
    std::string key;  // empty for an index (a key may be empty too: then isIndex tells)
    std::size_t index = 0;
    bool isIndex = false;
};

JsonPath JsonPath::key(std::string name) const {
    return JsonPath(std::make_shared<const Segment>(Segment{last_, std::move(name), 0, false}));
}

JsonPath JsonPath::index(std::size_t i) const {
    return JsonPath(std::make_shared<const Segment>(Segment{last_, {}, i, true}));
}

std::vector<std::string> JsonPath::parts() const {
    std::vector<const Segment*> segments;
    for (const Segment* s = last_.get(); s; s = s->parent.get()) segments.push_back(s);
    std::vector<std::string> parts;
    bool keyOpen = false;  // the last part is a key still without its index
    for (auto it = segments.rbegin(); it != segments.rend(); ++it) {
        const Segment& s = **it;
        if (!s.isIndex) {
            parts.push_back(s.key);
            keyOpen = true;
            continue;
        }
        std::string index(1, '[');  // not "[" + ... + "]": GCC 12 warns falsely (-Wrestrict) on that
        index.append(std::to_string(s.index)).push_back(']');
        if (keyOpen) parts.back() += index;
        else parts.push_back(index);
        keyOpen = false;
    }
    return parts;
}

namespace {

// Appends `part` after `text` the way the loader joins them: "." before a key.
void append(std::string& text, const std::string& part) {
    if (!text.empty() && !part.starts_with('[')) text += '.';
    text += part;
}

}  // namespace

std::string JsonPath::text() const {
    const std::vector<std::string> parts = this->parts();
    std::string head, tail;
    const bool shorten = parts.size() > kShortenAbove;
    const std::size_t headEnd = shorten ? kHeadParts : parts.size();
    for (std::size_t i = 0; i < headEnd; ++i) append(head, parts[i]);
    if (!shorten) return head;
    for (std::size_t i = parts.size() - kTailParts; i < parts.size(); ++i) append(tail, parts[i]);
    return head + "...(" + std::to_string(parts.size() - kHeadParts - kTailParts) + " more)..." + tail;
}

}  // namespace vkphong::import
