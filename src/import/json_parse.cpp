#include "import/json_parse.h"
#include "import/json_path.h"

#include <algorithm>
#include <set>
#include <vector>

namespace vkphong::import {
namespace {

// 1-based line and column of the 1-based byte position nlohmann reports (the last
// character it read), as its own messages count them.
std::string location(std::string_view text, std::size_t byte) {
    const std::size_t before = std::min(byte > 0 ? byte - 1 : 0, text.size());
    const std::string_view head = text.substr(0, before);
    const auto line = 1 + std::count(head.begin(), head.end(), '\n');
    const std::size_t lastNewline = head.rfind('\n');
    const std::size_t column = lastNewline == std::string_view::npos ? byte : byte - (lastNewline + 1);
    return std::to_string(line) + ":" + std::to_string(column);
}

// nlohmann's "last read: '...'" holds the token it stopped in, a string of megabytes
// perhaps: cut to kMaxQuoted characters as inQuotes cuts.
std::string cutLastRead(std::string message) {
    const std::string open = "last read: '";
    const std::size_t start = message.find(open);
    if (start == std::string::npos) return message;
    const std::size_t from = start + open.size(), expected = message.rfind("'; expected");
    const std::size_t end = expected != std::string::npos && expected >= from ? expected : message.rfind('\'');
    if (end == std::string::npos || end < from || end - from <= kMaxQuoted) return message;
    return message.replace(from, end - from, message.substr(from, kMaxQuoted) + "...");
}

// nlohmann's message without its "[json.exception...] parse error at line L, column C: "
// prefix and the "syntax error while parsing X - " part that the caller's prefix says.
std::string syntaxMessage(const std::string& what) {
    const std::size_t dash = what.find(" - ");
    if (dash != std::string::npos) return cutLastRead(what.substr(dash + 3));
    const std::size_t colon = what.find(": ");
    return cutLastRead(colon == std::string::npos ? what : what.substr(colon + 2));
}

// A SAX pass over the text before nlohmann builds the document: it follows the JSON
// path of each object and array to refuse a key given twice in one object and nesting
// deeper than kMaxJsonDepth, and turns nlohmann's errors into messages with line and
// column (it reports a number overflow such as 1e999 without a position; here the
// position comes along). Comments may repeat, and what they hold is not looked at.
// (nlohmann's parser callback could do this in the one parse, but it scans the whole
// parent container at the end of each object: quadratic in an array of objects.)
class DocumentCheck : public nlohmann::json_sax<Json> {
public:
    DocumentCheck(std::string_view text, const std::string& file) : text_(text), file_(file) {}

    bool null() override { return element(); }
    bool boolean(bool) override { return element(); }
    bool number_integer(number_integer_t) override { return element(); }
    bool number_unsigned(number_unsigned_t) override { return element(); }
    bool number_float(number_float_t, const string_t&) override { return element(); }
    bool string(string_t&) override { return element(); }
    bool binary(binary_t&) override { return element(); }
    bool start_object(std::size_t) override { return open(false); }
    bool key(string_t& name) override;
    bool end_object() override { return close(); }
    bool start_array(std::size_t) override { return open(true); }
    bool end_array() override { return close(); }
    bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& e) override;

private:
    struct Frame {
        JsonPath path;
        bool array = false;
        bool ignored = false;  // inside a comment's value
        std::size_t next = 0;  // array: the index of the next element
        std::string lastKey;   // object: the key whose value comes next
        std::set<std::string, std::less<>> keys;
    };

    // A value that is not an object or array: in an array, the next index is taken.
    bool element() {
        if (!frames_.empty() && frames_.back().array) ++frames_.back().next;
        return true;
    }

    bool open(bool array);

    bool close() {
        frames_.pop_back();
        return true;
    }

    [[noreturn]] void fail(const JsonPath& path, const std::string& what) const {
        throw SceneError(file_ + ": " + (path.empty() ? "" : path.text() + ": ") + what);
    }

    std::string_view text_;
    const std::string& file_;
    std::vector<Frame> frames_;
};

bool DocumentCheck::open(bool array) {
    Frame frame{{}, array, false, 0, {}, {}};
    if (!frames_.empty()) {
        Frame& parent = frames_.back();
        frame.path = parent.array ? parent.path.index(parent.next++) : parent.path.key(parent.lastKey);
        frame.ignored = parent.ignored || (!parent.array && isComment(parent.lastKey));
    }
    if (frames_.size() == kMaxJsonDepth) {
        fail(frame.path, "JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    }
    frames_.push_back(std::move(frame));
    return true;
}

bool DocumentCheck::key(string_t& name) {
    Frame& object = frames_.back();
    object.lastKey = name;
    if (!object.ignored && !isComment(name) && !object.keys.insert(name).second) {
        fail(object.path.key(name), "duplicate key " + inQuotes(name));
    }
    return true;
}

// `position` is the 1-based byte nlohmann stopped at: for a number out of range
// ("number overflow parsing '1e999'"), the number's last character.
bool DocumentCheck::parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& e) {
    const std::string what = e.what();
    if (dynamic_cast<const Json::out_of_range*>(&e) == nullptr) {
        throw SceneError(file_ + ":" + location(text_, position) + ": syntax error: " + syntaxMessage(what));
    }
    const std::size_t open = what.find('\''), close = what.rfind('\'');
    const std::string number = open < close ? what.substr(open + 1, close - open - 1) : "";
    const std::size_t start = position >= number.size() ? position + 1 - number.size() : position;
    throw SceneError(file_ + ":" + location(text_, start) + ": number out of range: " + number.substr(0, kMaxQuoted) +
                     (number.size() > kMaxQuoted ? "..." : ""));
}

}  // namespace

Json parseJson(std::string_view text, const std::string& file) {
    DocumentCheck check(text, file);
    (void)Json::sax_parse(text, &check);  // throws on any problem
    return Json::parse(text);
}

}  // namespace vkphong::import
