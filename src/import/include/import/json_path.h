// JSON paths such as root.children[1].transform[0].rotate.axis, as the scene file
// reader's and the glTF checks' messages name elements (so here, below both): cheap to
// extend (the reader keeps one per node, scenefile/node_paths.h), shortened when written out.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace vkphong::import {

class JsonPath {
public:
    JsonPath() = default;  // the document itself: the empty path

    // The member `name` of this object, or element `i` of this array. O(1): the new
    // path shares this one's segments.
    JsonPath key(std::string name) const;
    JsonPath index(std::size_t i) const;

    bool empty() const { return !last_; }

    // "root.children[0].geometry[1]". A path of more than kShortenAbove parts (a part is
    // a key with the index after it, or an index alone: "children[0]", "mesh", "[2]")
    // keeps its first kHeadParts and last kTailParts around "...(N more)...".
    std::string text() const;

    static constexpr std::size_t kShortenAbove = 12, kHeadParts = 3, kTailParts = 5;

private:
    struct Segment;
    std::vector<std::string> parts() const;  // in order, each as written after the one before
    explicit JsonPath(std::shared_ptr<const Segment> last) : last_(std::move(last)) {}
    std::shared_ptr<const Segment> last_;
};

}  // namespace vkphong::import
